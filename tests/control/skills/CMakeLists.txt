kitchensim_add_test(control_skills_test
  SOURCES
    affinity_test.cpp
    efficiency_test.cpp
    memory_factor_test.cpp
    skill_library_test.cpp
    skill_state_test.cpp
  LIBS kitchensim_control)
