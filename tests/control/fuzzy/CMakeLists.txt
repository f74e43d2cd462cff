kitchensim_add_test(control_fuzzy_test
  SOURCES rule_base_test.cpp rule_file_checks_test.cpp
  LIBS kitchensim_control)
