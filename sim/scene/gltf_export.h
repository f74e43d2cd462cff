#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "perception/vision/camera_model.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// A camera to show in a glTF file: its node sits on the mount's optical frame C.
struct GltfCamera {
  std::string name;
  int mount = -1;  ///< scene node whose frame is C (OpenCV optical: z forward, y down)
  perception::CameraModel model;
};

/// An episode's motion: at times_s[k] every scene node i stands at X_WN[k][i]. Times are
/// strictly increasing [s]; every key holds one pose per scene node.
struct GltfAnimation {
  std::string name = "episode";
  std::vector<double> times_s;
  std::vector<std::vector<Eigen::Isometry3d>> X_WN;
};

/// What a glTF file shows: the scene's visual geometry at the poses X_WN (one per scene node),
/// cameras, and optionally an animation that moves them.
struct GltfContent {
  const Scene* scene = nullptr;
  std::vector<Eigen::Isometry3d> X_WN;
  std::vector<GltfCamera> cameras;
  std::optional<GltfAnimation> animation;
};

enum class GltfFormat { kBinary, kText };

/// The format a file name asks for: .glb binary, .gltf text. Nothing for another extension.
std::optional<GltfFormat> GltfFormatForPath(const std::filesystem::path& path);

/// glTF 2.0 as a viewer loads it. Every node with a shape becomes a glTF node of the same name
/// (a child of the root "world", posed in the world frame) with a mesh and a material from its
/// look; each camera a node of its name with a perspective camera (glTF's camera looks along its
/// -z with y up: C turned by pi about x); the animation one channel pair (translation,
/// rotation; linear) per node that moves, keyed at the animation's times. The root turns the
/// z-up world into glTF's y-up, so any viewer shows it upright. Text files embed the buffer as
/// a base64 data URI, so one file holds everything. Declares no extension: none is used.
std::string GltfBytes(const GltfContent& content, GltfFormat format);

/// Writes GltfBytes through an AtomicFile, in the format of the extension.
/// @throws InputError for an extension other than .glb or .gltf, OutputError when the file
///         cannot be written.
void ExportGltf(const GltfContent& content, const std::filesystem::path& path);

/// The scene at one set of poses, without cameras (ExportGltf above).
void ExportGltf(const Scene& scene, const std::vector<Eigen::Isometry3d>& X_WN,
                const std::filesystem::path& path);

}  // namespace kitchensim::sim
