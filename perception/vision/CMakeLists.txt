target_sources(kitchensim_perception PRIVATE
  calibration_file.cpp
  camera_model.cpp
  colour_blob_detector.cpp
  image_part.cpp
  object_appearance.cpp
  object_tracker.cpp
  palm_camera_localizer.cpp
  quality_monitor.cpp
  stereo_localizer.cpp
  tile_bounds.cpp
  visual_estimate.cpp
)
