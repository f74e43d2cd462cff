target_sources(kitchensim_perception PRIVATE
  gcc_phat.cpp
  microphone_array.cpp
  sound_classifier.cpp
  sound_event_detector.cpp
  sound_features.cpp
  srp_phat.cpp
  wav_file.cpp
)
