target_sources(kitchensim_perception PRIVATE
  microphone_array.cpp
)
