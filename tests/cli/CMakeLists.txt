kitchensim_add_test(cli_test
  SOURCES app_test.cpp case_study_test.cpp collision_monitor_test.cpp episode_audio_test.cpp episode_view_test.cpp event_log_test.cpp frame_export_test.cpp listen_command_test.cpp option_checks_test.cpp run_command_test.cpp task_config_test.cpp
  LIBS kitchensim_experiment assimp::assimp)
add_dependencies(cli_test kitchensim)
# whole episodes of the numbered scenarios: in the default suite, not in the sanitizer one
kitchensim_add_test(cli_scenario_test
  SOURCES assembly_test.cpp scenario_test.cpp task_rename_test.cpp
  LIBS kitchensim_experiment
  LABELS scenario)
add_subdirectory(sweep)
# windows on and off decide alike: two seeds by default, 20 seeds of two scenarios as acceptance
kitchensim_add_test(cli_window_test
  SOURCES window_equivalence_test.cpp
  LIBS kitchensim_experiment
  LABELS scenario)
kitchensim_add_test(cli_window_acceptance
  SOURCES window_equivalence_test.cpp
  LIBS kitchensim_experiment
  LABELS acceptance)
# render on demand decides as with every frame rendered: two episodes by default, 30 as acceptance
kitchensim_add_test(cli_render_on_demand_test
  SOURCES render_on_demand_test.cpp
  LIBS kitchensim_experiment
  LABELS scenario)
kitchensim_add_test(cli_render_on_demand_acceptance
  SOURCES render_on_demand_test.cpp
  LIBS kitchensim_experiment
  LABELS acceptance)
