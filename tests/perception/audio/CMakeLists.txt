kitchensim_add_test(perception_audio_test
  SOURCES microphone_array_test.cpp
  LIBS kitchensim_perception)
