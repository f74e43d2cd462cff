kitchensim_add_test(sim_physics_test
  SOURCES physics_world_test.cpp physics_monitor_test.cpp
  LIBS kitchensim_sim PkgConfig::BULLET)
