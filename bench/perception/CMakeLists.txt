# Perception benchmarks. The stereo bench draws its frames with the OpenCV scene synthesiser of
# the vision tests until the Embree renderer can make them.
add_executable(perception_stereo_bench
  stereo_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/perception/vision/synthetic_images.cpp)
kitchensim_target_defaults(perception_stereo_bench)
target_link_libraries(perception_stereo_bench PRIVATE kitchensim_perception benchmark::benchmark)
