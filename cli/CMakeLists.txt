# kitchensim_experiment: the experiment layer (episode runner, recorders, commands);
# kitchensim: the executable.
add_library(kitchensim_experiment
  app.cpp
  collision_monitor.cpp
  episode.cpp
  episode_audio.cpp
  event_log.cpp
  memory_file.cpp
  option_checks.cpp
  physics_fault_record.cpp
  run_manifest.cpp
  scenario.cpp
  scenario_audio.cpp
  task_config.cpp
  perception_stage.cpp
  task_episode.cpp
  task_recorder.cpp
  trace_recorder.cpp
  commands/commands.cpp
  commands/export_command.cpp
  commands/run_command.cpp
  commands/scene_command.cpp
  commands/fuzzy_command.cpp
  commands/net_command.cpp
  commands/locate_command.cpp
  commands/robot_command.cpp
  commands/render_command.cpp
  commands/localize_command.cpp
  commands/listen_command.cpp
  commands/sweep_command.cpp
  commands/merge_command.cpp
  commands/replay_command.cpp
  commands/vocabulary_command.cpp
  sweep/aggregate.cpp
  sweep/episode_draw.cpp
  sweep/episode_journal.cpp
  sweep/episode_table.cpp
  sweep/parameter_path.cpp
  sweep/statistics.cpp
  sweep/sweep_manifest.cpp
  sweep/sweep_lock.cpp
  sweep/sweep_progress.cpp
  sweep/sweep_runner.cpp
  sweep/sweep_spec.cpp
)
kitchensim_target_defaults(kitchensim_experiment)
target_link_libraries(kitchensim_experiment PUBLIC kitchensim_control)
target_link_libraries(kitchensim_experiment PUBLIC kitchensim_common kitchensim_perception CLI11::CLI11)
target_link_libraries(kitchensim_experiment PUBLIC kitchensim_sim)
target_compile_definitions(kitchensim_experiment PRIVATE KITCHENSIM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

add_executable(kitchensim main.cpp)
kitchensim_target_defaults(kitchensim)
target_link_libraries(kitchensim PRIVATE kitchensim_experiment)
