# kitchensim_experiment: the experiment layer (episode runner, recorders, commands);
# kitchensim: the executable.
add_library(kitchensim_experiment
  app.cpp
  commands/commands.cpp
)
kitchensim_target_defaults(kitchensim_experiment)
target_link_libraries(kitchensim_experiment PUBLIC kitchensim_common CLI11::CLI11)

add_executable(kitchensim main.cpp)
kitchensim_target_defaults(kitchensim)
target_link_libraries(kitchensim PRIVATE kitchensim_experiment)
