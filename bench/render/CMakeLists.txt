add_executable(render_bench render_bench.cpp)
kitchensim_target_defaults(render_bench)
target_link_libraries(render_bench PRIVATE kitchensim_sim benchmark::benchmark embree)
target_compile_definitions(render_bench PRIVATE KITCHENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
