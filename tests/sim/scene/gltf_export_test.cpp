#include "sim/scene/gltf_export.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <set>

#include "sim/scene/mesh_loader.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::sim {
namespace {

TEST(GltfExportTest, ExportedSceneImportsAgainWithTheSameNodes) {
  MeshCache meshes;
  const Scene scene = LoadScene(
      std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml", meshes);
  const auto path = std::filesystem::temp_directory_path() / "kitchensim_export_test.glb";
  ExportGltf(scene, scene.initial_world_poses(), path);

  Assimp::Importer importer;
  const aiScene* in = importer.ReadFile(path.string(), aiProcess_Triangulate);
  ASSERT_NE(in, nullptr) << importer.GetErrorString();
  std::set<std::string> exported, expected;
  std::vector<const aiNode*> stack = {in->mRootNode};
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    if (n->mNumMeshes > 0) exported.insert(n->mName.C_Str());
    for (unsigned c = 0; c < n->mNumChildren; ++c) stack.push_back(n->mChildren[c]);
  }
  for (const auto& n : scene.nodes()) {
    if (n.shape) expected.insert(n.name);
  }
  EXPECT_EQ(exported, expected);

  // and the geometry comes back where it was: the loader turns glTF's y-up into z-up
  const TriangleMesh all = LoadMesh(path);
  EXPECT_NEAR(all.Min().z(), -0.1, 1e-4) << "the floor's underside";
  EXPECT_NEAR(all.Max().z(), 2.7, 1e-4) << "the ceiling's top";
}

}  // namespace
}  // namespace kitchensim::sim
