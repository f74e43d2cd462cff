kitchensim_add_test(sim_acoustics_test
  SOURCES acoustic_scene_test.cpp classification_test.cpp early_report_test.cpp
          localization_statistics.cpp localization_test.cpp modal_model_test.cpp
          propagation_test.cpp report_statistics.cpp scene_room_test.cpp
  LIBS kitchensim_sim)

# long runs: the full localisation statistics, classification over 300 events, the early
# report's latency over 600 events per SNR, the choice of the early window, and the regeneration
# of the shipped classifier (ctest -L acceptance)
kitchensim_add_test(sim_acoustics_acceptance_test
  SOURCES classification_acceptance_test.cpp classifier_training_test.cpp
          early_report_acceptance_test.cpp early_window_acceptance_test.cpp
          localization_acceptance_test.cpp
          localization_statistics.cpp report_statistics.cpp
  LIBS kitchensim_sim
  LABELS acceptance)

# `kitchensim localize` on simulated recordings, in-process through cli::RunCommandLine
kitchensim_add_test(sim_acoustics_cli_test
  SOURCES localize_command_test.cpp
  LIBS kitchensim_experiment)
add_dependencies(sim_acoustics_cli_test kitchensim)
