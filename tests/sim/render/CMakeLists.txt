# tests of sim/render: the renderer against analytic ray casts and OpenCV's projection, the
# sensor model's faults and noise, the scenario's camera configuration
kitchensim_add_test(sim_render_test
  SOURCES
    camera_config_test.cpp
    camera_rays_test.cpp
    camera_sensor_test.cpp
    renderer_test.cpp
    sensor_model_test.cpp
  LIBS kitchensim_sim ${OpenCV_LIBS})

kitchensim_add_test(sim_render_pipeline_test
  SOURCES stereo_pipeline_test.cpp
  LIBS kitchensim_experiment)
