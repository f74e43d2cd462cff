#include "sim/scene/gltf_export.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <set>

#include "common/input_error.h"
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

TEST(GltfExportTest, AnAnimationAndCamerasImportAsTheyWereWritten) {
  MeshCache meshes;
  const Scene scene = LoadScene(
      std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml", meshes);
  const int mug = *scene.Find("white_mug");
  GltfContent content;
  content.scene = &scene;
  content.X_WN = scene.initial_world_poses();
  // the mug slides 0.2 m along x and turns a quarter about z over a second
  GltfAnimation animation;
  for (int k = 0; k <= 10; ++k) {
    std::vector<Eigen::Isometry3d> X = scene.initial_world_poses();
    X[static_cast<std::size_t>(mug)].translation().x() += 0.02 * k;
    X[static_cast<std::size_t>(mug)].linear() =
        Eigen::AngleAxisd(0.05 * M_PI * k, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    animation.times_s.push_back(0.1 * k);
    animation.X_WN.push_back(X);
  }
  content.animation = animation;
  perception::CameraModel model;
  model.K = cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1);
  model.width_px = 640;
  model.height_px = 480;
  content.cameras.push_back({"watcher", mug, model});
  for (const char* name : {"animated.glb", "animated.gltf"}) {
    const auto path = std::filesystem::temp_directory_path() / name;
    ExportGltf(content, path);
    Assimp::Importer importer;
    const aiScene* in = importer.ReadFile(path.string(), 0);
    ASSERT_NE(in, nullptr) << importer.GetErrorString();
    ASSERT_EQ(in->mNumCameras, 1u);
    EXPECT_STREQ(in->mCameras[0]->mName.C_Str(), "watcher");
    EXPECT_NEAR(in->mCameras[0]->mAspect, 640.0 / 480.0, 1e-6) << name;
    ASSERT_EQ(in->mNumAnimations, 1u);
    const aiAnimation& a = *in->mAnimations[0];
    // the mug and the camera on it move; nothing else has a track
    ASSERT_EQ(a.mNumChannels, 2u) << name;
    const aiNodeAnim* track = nullptr;
    for (unsigned c = 0; c < a.mNumChannels; ++c) {
      if (std::string(a.mChannels[c]->mNodeName.C_Str()) == "white_mug") track = a.mChannels[c];
    }
    ASSERT_NE(track, nullptr);
    ASSERT_EQ(track->mNumPositionKeys, 11u);
    const Eigen::Vector3d p_last =
        animation.X_WN.back()[static_cast<std::size_t>(mug)].translation();
    EXPECT_NEAR(track->mPositionKeys[10].mValue.x, p_last.x(), 1e-6);
    EXPECT_NEAR(track->mPositionKeys[10].mValue.z, p_last.z(), 1e-6);
    EXPECT_NEAR(
        track->mPositionKeys[10].mTime * (a.mTicksPerSecond > 0 ? 1.0 / a.mTicksPerSecond : 1.0),
        1.0, 1e-6);
  }
  // no extension is declared: none is used
  const std::string text = GltfBytes(content, GltfFormat::kText);
  EXPECT_EQ(text.find("extensions"), std::string::npos);
  EXPECT_THROW(ExportGltf(content, std::filesystem::temp_directory_path() / "scene.obj"),
               InputError);
}

}  // namespace
}  // namespace kitchensim::sim
