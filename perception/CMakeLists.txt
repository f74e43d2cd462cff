# kitchensim_perception: measurements from raw sensor data with OpenCV. Depends on nothing of
# ours but common/, so that it runs on recorded images and sounds exactly as on simulated ones.
add_library(kitchensim_perception)
kitchensim_target_defaults(kitchensim_perception)
target_link_libraries(kitchensim_perception PUBLIC kitchensim_common ${OpenCV_LIBS} PkgConfig::SNDFILE)
target_include_directories(kitchensim_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
add_subdirectory(audio)
add_subdirectory(vision)
