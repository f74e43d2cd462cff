# tests of sim/disturbances
kitchensim_add_test(sim_disturbances_test
  SOURCES disturbance_schedule_test.cpp random_value_test.cpp
  LIBS kitchensim_sim)
