# kitchensim_experiment: the experiment layer (episode runner, recorders, commands);
# kitchensim: the executable.
add_library(kitchensim_experiment
  app.cpp
  asset_argument.cpp
  collision_monitor.cpp
  episode.cpp
  episode_audio.cpp
  episode_view.cpp
  event_log.cpp
  external_program.cpp
  frame_export.cpp
  frame_options.cpp
  image_files.cpp
  load_warnings.cpp
  output_format.cpp
  memory_file.cpp
  option_checks.cpp
  physics_fault_record.cpp
  perception_stage.cpp
  resolved_configuration.cpp
  run_manifest.cpp
  run_summary.cpp
  scenario.cpp
  scenario_audio.cpp
  task_config.cpp
  task_episode.cpp
  task_recorder.cpp
  trace_columns.cpp
  trace_recorder.cpp
  trace_states.cpp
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

# `cmake --install build [--prefix P]`: the binary in P/bin, the assets it reads by default in
# P/share/kitchensim/assets (found relative to the binary; KITCHENSIM_ASSETS overrides), the
# plotting scripts in P/share/kitchensim/scripts
install(TARGETS kitchensim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kitchensim/assets)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot-run ${PROJECT_SOURCE_DIR}/scripts/plot-sweep
        ${PROJECT_SOURCE_DIR}/scripts/frame-strip
        DESTINATION ${CMAKE_INSTALL_DATADIR}/kitchensim/scripts)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/kitchensim_plotting.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/kitchensim/scripts)
