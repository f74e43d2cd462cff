kitchensim_add_test(sim_robot_test
  SOURCES robot_articulation_test.cpp
  LIBS kitchensim_sim kitchensim_control)
kitchensim_add_test(sim_grasp_test
  SOURCES grasp_test.cpp
  LIBS kitchensim_sim kitchensim_control)
kitchensim_add_test(sim_grasp_acceptance
  SOURCES grasp_test.cpp
  LIBS kitchensim_sim kitchensim_control
  LABELS acceptance)
