# kitchensim_common: what every module shares: typed input errors, YAML reading with file and
# line, atomic output files, named random streams, CSV and JSON formatting, and the checked URDF
# robot description that the simulator's multibody and the control's kinematics both build on.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/common/version.h @ONLY)
add_library(kitchensim_common
  atomic_file.cpp
  csv.cpp
  input_error.cpp
  input_limits.cpp
  message_text.cpp
  json_writer.cpp
  random.cpp
  urdf_attributes.cpp
  robot_description.cpp
  xml_outline.cpp
  yaml_node.cpp
)
kitchensim_target_defaults(kitchensim_common)
target_include_directories(kitchensim_common PUBLIC ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(kitchensim_common PUBLIC yaml-cpp Eigen3::Eigen PkgConfig::URDFDOM)
