target_sources(kitchensim_sim PRIVATE
  disturbance_schedule.cpp
  random_value.cpp
  sensor_faults.cpp
)
