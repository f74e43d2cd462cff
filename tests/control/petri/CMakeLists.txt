kitchensim_add_test(control_petri_test
  SOURCES
    net_test.cpp
    net_loader_test.cpp
    net_export_test.cpp
  LIBS kitchensim_control)
