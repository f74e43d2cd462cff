target_sources(kitchensim_sim PRIVATE
  camera_config.cpp
  camera_rays.cpp
  camera_sensor.cpp
  renderer.cpp
  sensor_model.cpp
)
