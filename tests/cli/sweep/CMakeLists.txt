kitchensim_add_test(cli_sweep_test
  SOURCES statistics_test.cpp sweep_spec_test.cpp sweep_runner_test.cpp sweep_lock_test.cpp episode_table_test.cpp
  LIBS kitchensim_experiment)
add_dependencies(cli_sweep_test kitchensim)
