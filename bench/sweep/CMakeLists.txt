add_executable(sweep_bench sweep_bench.cpp)
kitchensim_target_defaults(sweep_bench)
target_link_libraries(sweep_bench PRIVATE kitchensim_experiment benchmark::benchmark)
target_compile_definitions(sweep_bench PRIVATE KITCHENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
