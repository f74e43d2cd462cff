#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "sim/render/renderer.h"
#include "sim/scene/scene.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::sim::testing {

inline Scene LoadInline(const std::string& yaml) {
  MeshCache meshes;
  return LoadSceneFromString(yaml, "inline.yaml", meshes);
}

/// The optical frame C of a camera at p_W looking along world +x (x_C = -y_W, y_C = -z_W).
inline Eigen::Isometry3d CameraLookingAlongX(const Eigen::Vector3d& p_W) {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  X_WC.translation() = p_W;
  return X_WC;
}

/// A renderer of `scene` posed as loaded.
inline std::unique_ptr<Renderer> PosedRenderer(const Scene& scene, RenderOptions options = {}) {
  auto renderer =
      std::make_unique<Renderer>(std::make_shared<const RenderGeometry>(scene), options);
  renderer->SetPoses(scene.initial_world_poses());
  return renderer;
}

}  // namespace kitchensim::sim::testing
