# Control benchmarks: decision cost against the number of alternatives, and one control tick of
# the case study (fuzzy evaluations and decision).
add_executable(control_decision_bench decision_bench.cpp)
kitchensim_target_defaults(control_decision_bench)
target_compile_definitions(control_decision_bench PRIVATE KITCHENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(control_decision_bench PRIVATE kitchensim_control benchmark::benchmark)
