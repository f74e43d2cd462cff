#include "sim/scene/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <sstream>

#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/message_text.h"
#include "common/xml_outline.h"

namespace kitchensim::sim {
namespace {

std::string Extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The rotation that takes the file's up axis to +z.
Eigen::Matrix3d UpAxisToZ(UpAxis up) {
  switch (up) {
    case UpAxis::kX:  // x up: rotate -90 deg about y
      return Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    case UpAxis::kY:  // y up (and -z forward): rotate +90 deg about x
      return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case UpAxis::kZ:
      break;
  }
  return Eigen::Matrix3d::Identity();
}

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = m[r][c];
  }
  return out;
}

// The formats the scene format documents. assimp reads some forty more, many through parsers
// that are little used and little tested; a file must say by its extension which it is.
constexpr const char* kMeshExtensions[] = {".obj", ".stl", ".ply", ".dae", ".gltf", ".glb"};

// The largest coordinate a vertex may have after scaling [m]: a kitchen is metres across, and
// Embree's and Bullet's single-precision bounds lose all resolution far beyond this.
constexpr double kMaxCoordinateM = 1e4;

// assimp's glTF reader parses JSON recursively and its COLLADA reader walks XML recursively:
// their nesting is checked before assimp sees the file.
void CheckMeshFile(const std::filesystem::path& path, const std::string& ext) {
  const std::string file = path.string();
  if (std::find(std::begin(kMeshExtensions), std::end(kMeshExtensions), ext) ==
      std::end(kMeshExtensions)) {
    throw InputError(file, 0, "",
                     "unsupported mesh type " + QuoteInput(ext) +
                         " (expected .obj, .stl, .ply, .dae, .gltf or .glb)");
  }
  const std::string bytes = ReadInputFile(path, limits::kMaxMeshBytes, "mesh");
  // OBJ, glTF and COLLADA are text: a NUL byte is never one of theirs, and assimp's OBJ reader
  // leaks the faces it has built when a line ends in one (found by fuzz_mesh)
  if (ext == ".obj" || ext == ".gltf" || ext == ".dae") CheckNoNulByte(bytes, file, "mesh");
  if (ext == ".gltf") {
    CheckBracketNesting(bytes, file, "[{", "]}");
  } else if (ext == ".dae") {
    internal::XmlOutline::Scan(bytes, file);
  } else if (ext == ".glb" && bytes.size() >= 20 && bytes.compare(16, 4, "JSON") == 0) {
    // GLB: a 12-byte header, then the JSON chunk: its length, its type, its text
    std::uint32_t length = 0;
    for (int k = 3; k >= 0; --k) length = (length << 8) | static_cast<unsigned char>(bytes[12 + k]);
    CheckBracketNesting(std::string_view(bytes).substr(20, length), file, "[{", "]}");
  }
}

void CheckVertex(const Eigen::Vector3d& p, unsigned index, const std::string& file) {
  if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxCoordinateM) {
    throw InputError(file, 0, "vertices",
                     "vertex " + std::to_string(index) + " lies at (" + FormatNumber(p.x()) + ", " +
                         FormatNumber(p.y()) + ", " + FormatNumber(p.z()) +
                         ") m after scaling: expected finite coordinates within " +
                         FormatNumber(kMaxCoordinateM) + " m");
  }
}

// Reads the file and returns one mesh per aiMesh instance, in world (file root) coordinates,
// already converted to z-up metres.
std::vector<TriangleMesh> Import(const std::filesystem::path& path,
                                 const MeshImportOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string(), 0, "", "mesh file not found");
  }
  const std::string ext = Extension(path);
  CheckMeshFile(path, ext);
  Assimp::Importer importer;
  // COLLADA: assimp applies <unit> and turns <up_axis> into +y up; we then take +y to +z below.
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_FindDegenerates);
  if (!scene || !scene->mRootNode) {
    throw InputError(path.string(), 0, "",
                     "cannot read mesh: " + EscapeInput(importer.GetErrorString(), 200));
  }
  UpAxis up = UpAxis::kZ;
  if (ext == ".dae" || ext == ".gltf" || ext == ".glb") up = UpAxis::kY;
  if (options.up_axis) up = *options.up_axis;
  const Eigen::Matrix3d R = UpAxisToZ(up);

  std::vector<TriangleMesh> parts;
  // walk the node tree so that every instance carries its accumulated transform
  std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack = {
      {scene->mRootNode, ToEigen(scene->mRootNode->mTransformation)}};
  while (!stack.empty()) {
    auto [node, T] = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
      TriangleMesh part;
      part.vertices.reserve(m->mNumVertices);
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const Eigen::Vector4d p =
            T * Eigen::Vector4d(m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z, 1.0);
        part.vertices.push_back((R * p.head<3>()).cwiseProduct(options.scale));
        CheckVertex(part.vertices.back(), v, path.string());
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no surface
        if (face.mIndices[0] >= m->mNumVertices || face.mIndices[1] >= m->mNumVertices ||
            face.mIndices[2] >= m->mNumVertices) {
          throw InputError(path.string(), 0, "faces",
                           "face " + std::to_string(f) + " names a vertex the mesh does not have");
        }
        part.triangles.emplace_back(face.mIndices[0], face.mIndices[1], face.mIndices[2]);
      }
      // a negative scale mirrors the mesh; keep the winding counter-clockwise from outside
      if (options.scale.prod() < 0) {
        for (auto& t : part.triangles) std::swap(t[1], t[2]);
      }
      if (!part.empty()) parts.push_back(std::move(part));
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) {
      const aiNode* child = node->mChildren[c];
      stack.emplace_back(child, T * ToEigen(child->mTransformation));
    }
  }
  if (parts.empty()) throw InputError(path.string(), 0, "", "mesh has no triangles");
  return parts;
}

}  // namespace

TriangleMesh LoadMesh(const std::filesystem::path& path, const MeshImportOptions& options) {
  TriangleMesh merged;
  for (const auto& part : Import(path, options)) merged.Append(part);
  return merged;
}

std::vector<TriangleMesh> LoadMeshParts(const std::filesystem::path& path,
                                        const MeshImportOptions& options) {
  return Import(path, options);
}

std::shared_ptr<const TriangleMesh> MeshCache::Get(const std::filesystem::path& path,
                                                   const MeshImportOptions& options) {
  std::ostringstream key;
  key << std::filesystem::absolute(path).lexically_normal().string() << "|"
      << options.scale.transpose() << "|"
      << (options.up_axis ? static_cast<int>(*options.up_axis) : -1);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = meshes_.find(key.str());
  if (it != meshes_.end()) return it->second;
  auto mesh = std::make_shared<const TriangleMesh>(LoadMesh(path, options));
  meshes_.emplace(key.str(), mesh);
  return mesh;
}

}  // namespace kitchensim::sim
