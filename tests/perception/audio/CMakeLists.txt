kitchensim_add_test(perception_audio_test
  SOURCES microphone_array_test.cpp sound_classifier_test.cpp sound_event_detector_test.cpp
          wav_file_test.cpp
  LIBS kitchensim_perception PkgConfig::SNDFILE)
