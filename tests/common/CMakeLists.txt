kitchensim_add_test(common_test
  SOURCES yaml_node_test.cpp message_text_test.cpp input_limits_test.cpp random_test.cpp csv_test.cpp atomic_file_test.cpp json_writer_test.cpp sha256_test.cpp robot_description_test.cpp
  LIBS kitchensim_common)
