target_sources(kitchensim_sim PRIVATE
  sensor_suite.cpp
)
