kitchensim_add_test(cli_test
  SOURCES app_test.cpp run_command_test.cpp
  LIBS kitchensim_experiment)
add_dependencies(cli_test kitchensim)
add_subdirectory(sweep)
