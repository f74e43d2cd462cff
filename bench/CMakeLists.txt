# Benchmarks report ratios against a floor measured in the same run (see README "Benchmarks").
add_subdirectory(sim)
add_subdirectory(control)
