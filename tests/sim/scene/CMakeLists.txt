kitchensim_add_test(sim_scene_test
  SOURCES mesh_loader_test.cpp scene_loader_test.cpp shape_test.cpp gltf_export_test.cpp
  LIBS kitchensim_sim)
