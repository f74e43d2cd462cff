kitchensim_add_test(control_task_test
  SOURCES task_definition_test.cpp task_executive_test.cpp target_estimate_test.cpp touch_probe_test.cpp
          held_object_estimate_test.cpp
  LIBS kitchensim_control)
