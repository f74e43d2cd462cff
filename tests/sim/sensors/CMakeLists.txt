# tests of sim/sensors: the cameras' calibration error, the pads' taxel arrays
kitchensim_add_test(sim_sensors_test
  SOURCES camera_calibration_error_test.cpp tactile_array_test.cpp
  LIBS kitchensim_sim ${OpenCV_LIBS})
