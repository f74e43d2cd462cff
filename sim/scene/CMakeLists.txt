target_sources(kitchensim_sim PRIVATE
  acoustic_material.cpp
  gltf_export.cpp
  mesh_loader.cpp
  pose_yaml.cpp
  robot_sensors.cpp
  scene.cpp
  scene_loader.cpp
  shape.cpp
  triangle_mesh.cpp
)
