target_sources(kitchensim_sim PRIVATE
  robot_articulation.cpp
  robot_drive.cpp
  robot_nodes.cpp
)
