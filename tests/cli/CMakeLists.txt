kitchensim_add_test(cli_test
  SOURCES app_test.cpp case_study_test.cpp collision_monitor_test.cpp episode_audio_test.cpp listen_command_test.cpp option_checks_test.cpp run_command_test.cpp
  LIBS kitchensim_experiment)
add_dependencies(cli_test kitchensim)
# whole episodes of the numbered scenarios: in the default suite, not in the sanitizer one
kitchensim_add_test(cli_scenario_test
  SOURCES scenario_test.cpp task_rename_test.cpp
  LIBS kitchensim_experiment
  LABELS scenario)
add_subdirectory(sweep)
