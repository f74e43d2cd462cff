# the whole default episode with its stages timed (issue 7's real-time factor and breakdown)
add_executable(episode_bench episode_bench.cpp)
kitchensim_target_defaults(episode_bench)
target_link_libraries(episode_bench PRIVATE kitchensim_experiment benchmark::benchmark embree
  PkgConfig::BULLET)
