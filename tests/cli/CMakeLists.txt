kitchensim_add_test(cli_test
  SOURCES app_test.cpp case_study_test.cpp episode_audio_test.cpp listen_command_test.cpp run_command_test.cpp
  LIBS kitchensim_experiment)
add_dependencies(cli_test kitchensim)
add_subdirectory(sweep)
