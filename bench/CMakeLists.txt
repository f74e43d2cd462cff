# Benchmarks report ratios against a floor measured in the same run (see README "Benchmarks").
add_subdirectory(acoustics)
add_subdirectory(cli)
add_subdirectory(control)
add_subdirectory(perception)
add_subdirectory(render)
add_subdirectory(sim)
add_subdirectory(sweep)

# control/arm: inverse kinematics solve time against one pose + Jacobian evaluation.
add_executable(arm_bench control/arm_bench.cpp)
kitchensim_target_defaults(arm_bench)
target_link_libraries(arm_bench PRIVATE kitchensim_control benchmark::benchmark)
target_compile_definitions(arm_bench PRIVATE KITCHENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KITCHENSIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
