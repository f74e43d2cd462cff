kitchensim_add_test(control_decision_test
  SOURCES
    decision_unit_test.cpp
    decision_record_test.cpp
  LIBS kitchensim_control)
