#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// Writes the scene's visual geometry as glTF 2.0 through assimp's exporter: binary (.glb) or
/// text (.gltf) by the file's extension. Every node with a shape becomes a glTF node of the same
/// name with its world pose `X_WN[i]`; its look becomes a material. The z-up world is turned to
/// glTF's y-up by the root node, so any viewer shows it upright. Written atomically.
/// @throws std::runtime_error when assimp cannot export.
void ExportGltf(const Scene& scene, const std::vector<Eigen::Isometry3d>& X_WN,
                const std::filesystem::path& path);

}  // namespace kitchensim::sim
