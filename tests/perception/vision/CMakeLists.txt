# perception/vision tests run on images synthesised with OpenCV (synthetic_images.h) whose
# ground truth is exact.
kitchensim_add_test(perception_vision_test
  SOURCES
    calibration_file_test.cpp
    camera_model_test.cpp
    colour_blob_detector_test.cpp
    object_appearance_test.cpp
    object_tracker_test.cpp
    palm_camera_localizer_test.cpp
    quality_monitor_test.cpp
    opencv_stereo_calibration.cpp
    stereo_localizer_test.cpp
    synthetic_images.cpp
    tile_bounds_test.cpp
  LIBS kitchensim_perception)

# `kitchensim locate` in-process through cli::RunCommandLine
kitchensim_add_test(perception_vision_locate_test
  SOURCES
    locate_command_test.cpp
    opencv_stereo_calibration.cpp
    synthetic_images.cpp
  LIBS kitchensim_experiment)
