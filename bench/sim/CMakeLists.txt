add_executable(physics_bench physics_bench.cpp)
kitchensim_target_defaults(physics_bench)
target_link_libraries(physics_bench PRIVATE kitchensim_sim benchmark::benchmark PkgConfig::BULLET)
target_compile_definitions(physics_bench PRIVATE KITCHENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
