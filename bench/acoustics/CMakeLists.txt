add_executable(acoustics_bench acoustics_bench.cpp)
kitchensim_target_defaults(acoustics_bench)
target_link_libraries(acoustics_bench PRIVATE kitchensim_sim benchmark::benchmark)
target_compile_definitions(acoustics_bench PRIVATE KITCHENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# the acoustics' share of the default episode: with and without the microphone array
add_executable(episode_audio_bench episode_audio_bench.cpp)
kitchensim_target_defaults(episode_audio_bench)
target_link_libraries(episode_audio_bench PRIVATE kitchensim_experiment benchmark::benchmark)
