# kitchensim_sim: the world and its synthetic sensors. Bullet and Embree types stay in here.
add_library(kitchensim_sim)
kitchensim_target_defaults(kitchensim_sim)
target_link_libraries(kitchensim_sim PUBLIC kitchensim_common kitchensim_perception Eigen3::Eigen
  PRIVATE PkgConfig::BULLET assimp::assimp embree)
add_subdirectory(scene)
add_subdirectory(physics)
add_subdirectory(disturbances)
add_subdirectory(robot)
add_subdirectory(render)
add_subdirectory(acoustics)
add_subdirectory(sensors)
