#include "sim/scene/gltf_export.h"

#include <assimp/scene.h>
#include <unistd.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <cctype>
#include <stdexcept>

namespace kitchensim::sim {
namespace {

aiMatrix4x4 ToAssimp(const Eigen::Matrix4d& m) {
  aiMatrix4x4 out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out[r][c] = static_cast<ai_real>(m(r, c));
  }
  return out;
}

aiMesh* ToAssimpMesh(const TriangleMesh& mesh, unsigned material) {
  auto* m = new aiMesh();
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mMaterialIndex = material;
  m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned i = 0; i < m->mNumVertices; ++i) {
    const auto& v = mesh.vertices[i];
    m->mVertices[i] = aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()),
                                 static_cast<ai_real>(v.z()));
  }
  m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k)
      m->mFaces[f].mIndices[k] = static_cast<unsigned>(mesh.triangles[f][k]);
  }
  return m;
}

}  // namespace

void ExportGltf(const Scene& scene, const std::vector<Eigen::Isometry3d>& X_WN,
                const std::filesystem::path& path) {
  std::vector<int> shaped;
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    if (scene.node(i).shape) shaped.push_back(i);
  }
  // aiScene frees everything it points to; allocate with new as assimp expects
  aiScene out;
  out.mRootNode = new aiNode("world");
  // z-up to y-up: rotate -90 degrees about x
  Eigen::Matrix4d R = Eigen::Matrix4d::Identity();
  R.block<3, 3>(0, 0) = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  out.mRootNode->mTransformation = ToAssimp(R);
  out.mNumMeshes = static_cast<unsigned>(shaped.size());
  out.mMeshes = new aiMesh*[std::max<std::size_t>(shaped.size(), 1)];
  out.mNumMaterials = std::max<unsigned>(out.mNumMeshes, 1);
  out.mMaterials = new aiMaterial*[out.mNumMaterials];
  out.mRootNode->mNumChildren = out.mNumMeshes;
  out.mRootNode->mChildren = new aiNode*[std::max<std::size_t>(shaped.size(), 1)];
  if (shaped.empty()) out.mMaterials[0] = new aiMaterial();
  for (unsigned k = 0; k < shaped.size(); ++k) {
    const SceneNode& n = scene.node(shaped[k]);
    auto* material = new aiMaterial();
    const aiColor4D colour(static_cast<ai_real>(n.look.rgb.x()),
                           static_cast<ai_real>(n.look.rgb.y()),
                           static_cast<ai_real>(n.look.rgb.z()), 1);
    material->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
    material->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
    const aiString name(n.name + "_look");
    material->AddProperty(&name, AI_MATKEY_NAME);
    out.mMaterials[k] = material;
    out.mMeshes[k] = ToAssimpMesh(n.shape->Tessellate(), k);
    out.mMeshes[k]->mName = aiString(n.name);
    auto* node = new aiNode(n.name);
    node->mTransformation = ToAssimp(X_WN[shaped[k]].matrix());
    node->mParent = out.mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{k};
    out.mRootNode->mChildren[k] = node;
  }

  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const char* format = ext == ".gltf" ? "gltf2" : "glb2";
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid()) + ext;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  Assimp::Exporter exporter;
  if (exporter.Export(&out, format, tmp.string()) != AI_SUCCESS) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("glTF export failed: " + std::string(exporter.GetErrorString()));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace kitchensim::sim
