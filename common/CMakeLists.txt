# kitchensim_common: what every module shares: typed input errors, YAML reading with file and
# line, atomic output files, named random streams, CSV and JSON formatting, and the checked URDF
# robot description that the simulator's multibody and the control's kinematics both build on.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/common/version.h @ONLY)
# the commit is looked up at every build, not only at configure time
set(build_commit_cpp ${PROJECT_BINARY_DIR}/generated/common/build_commit.cpp)
add_custom_target(kitchensim_build_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${build_commit_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildCommit.cmake
  BYPRODUCTS ${build_commit_cpp}
  COMMENT "Looking up the git commit of the build")
add_library(kitchensim_common
  ${build_commit_cpp}
  atomic_file.cpp
  temporary_file_cleanup.cpp
  csv.cpp
  input_error.cpp
  input_limits.cpp
  message_text.cpp
  json_writer.cpp
  random.cpp
  urdf_attributes.cpp
  robot_description.cpp
  sha256.cpp
  xml_outline.cpp
  yaml_node.cpp
)
kitchensim_target_defaults(kitchensim_common)
target_include_directories(kitchensim_common PUBLIC ${PROJECT_BINARY_DIR}/generated)
add_dependencies(kitchensim_common kitchensim_build_commit)
target_link_libraries(kitchensim_common PUBLIC yaml-cpp Eigen3::Eigen PkgConfig::URDFDOM)
