#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sim/scene/triangle_mesh.h"

namespace kitchensim::sim {

/// Which axis of a mesh file points up. Kitchensim's world is z-up.
enum class UpAxis { kX, kY, kZ };

/// How a mesh file's coordinates become metres in a z-up frame.
///
/// Conventions applied by default, so that files from common tools come in right side up:
/// - COLLADA (.dae): its `<unit meter=...>` and `<up_axis>` are honoured.
/// - glTF/GLB: metres and +y up, as the glTF specification fixes.
/// - OBJ, STL, PLY: no convention in the format; taken as metres and z-up (as URDF meshes are).
/// `up_axis` overrides the file's convention; `scale` multiplies after unit conversion.
struct MeshImportOptions {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::optional<UpAxis> up_axis;
};

/// Loads every triangle of a mesh file through assimp (OBJ+MTL, STL ASCII and binary, PLY, DAE,
/// glTF/GLB and whatever else assimp reads), merged into one mesh.
/// @throws InputError (file = the mesh file) when it is missing, unreadable or has no triangles.
TriangleMesh LoadMesh(const std::filesystem::path& path, const MeshImportOptions& options = {});

/// Loads a convex decomposition: each mesh of the file (an OBJ object or group, a glTF mesh) is
/// one convex piece. @throws InputError as LoadMesh.
std::vector<TriangleMesh> LoadMeshParts(const std::filesystem::path& path,
                                        const MeshImportOptions& options = {});

/// Loads each mesh file once and hands out shared read-only copies. Thread-safe.
class MeshCache {
 public:
  std::shared_ptr<const TriangleMesh> Get(const std::filesystem::path& path,
                                          const MeshImportOptions& options);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
};

}  // namespace kitchensim::sim
