#include "sim/scene/gltf_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "common/atomic_file.h"
#include "common/json_writer.h"
#include "common/version.h"

// Written here rather than through assimp's exporter: assimp 5.2 (Debian 12) writes no
// cameras, declares the extensions KHR_materials_volume and FB_ngon_encoding that nothing in
// the file uses, and writes a .gltf's buffer as a second file named after the first, which no
// temporary-then-rename writer can keep consistent. assimp's importer reads what we write (the
// tests check it with `assimp info`).

namespace kitchensim::sim {
namespace {

// glTF's enumerations (glTF 2.0 specification, 3.6 and 5.x)
constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;

struct BufferView {
  std::size_t offset = 0;
  std::size_t length = 0;
  int target = 0;  // 0: none (animation data)
};

struct Accessor {
  int view = 0;
  int component = kFloat;
  std::size_t count = 0;
  const char* type = "SCALAR";
  std::vector<double> min, max;  // empty: not written
};

// The binary buffer and its views and accessors, as the file will list them.
class BufferBuilder {
 public:
  // `components` floats per element; bounds are required for positions and animation times.
  int AddFloats(const std::vector<float>& data, int components, const char* type, int target,
                bool bounds) {
    Accessor a;
    a.view = AddView(data.data(), data.size() * sizeof(float), target);
    a.count = data.size() / static_cast<std::size_t>(components);
    a.type = type;
    if (bounds && a.count > 0) {
      a.min.assign(static_cast<std::size_t>(components), 1e300);
      a.max.assign(static_cast<std::size_t>(components), -1e300);
      for (std::size_t i = 0; i < data.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(components);
        a.min[c] = std::min(a.min[c], static_cast<double>(data[i]));
        a.max[c] = std::max(a.max[c], static_cast<double>(data[i]));
      }
    }
    accessors_.push_back(std::move(a));
    return static_cast<int>(accessors_.size()) - 1;
  }

  int AddIndices(const std::vector<std::uint32_t>& indices) {
    Accessor a;
    a.view = AddView(indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
    a.component = kUnsignedInt;
    a.count = indices.size();
    accessors_.push_back(std::move(a));
    return static_cast<int>(accessors_.size()) - 1;
  }

  const std::string& bytes() const { return bytes_; }
  const std::vector<BufferView>& views() const { return views_; }
  const std::vector<Accessor>& accessors() const { return accessors_; }

 private:
  int AddView(const void* data, std::size_t length, int target) {
    // every view starts 4-byte aligned, as float and uint32 accessors require (glTF 3.6.2.4);
    // the host is little-endian, as glTF's buffers are
    bytes_.resize((bytes_.size() + 3) / 4 * 4, '\0');
    views_.push_back({bytes_.size(), length, target});
    bytes_.append(static_cast<const char*>(data), length);
    return static_cast<int>(views_.size()) - 1;
  }

  std::string bytes_;
  std::vector<BufferView> views_;
  std::vector<Accessor> accessors_;
};

// glTF's quaternion order is x, y, z, w.
void WriteRotation(JsonWriter& w, const Eigen::Quaterniond& q) {
  w.BeginArray().Number(q.x()).Number(q.y()).Number(q.z()).Number(q.w()).EndArray();
}

void WritePose(JsonWriter& w, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d& p = X.translation();
  w.Key("translation").BeginArray().Number(p.x()).Number(p.y()).Number(p.z()).EndArray();
  w.Key("rotation");
  WriteRotation(w, Eigen::Quaterniond(X.linear()).normalized());
}

// glTF's camera looks along its -z with +y up; C looks along +z with +y down: a half turn
// about x.
Eigen::Isometry3d GltfCameraInC() {
  Eigen::Isometry3d X_CG = Eigen::Isometry3d::Identity();
  X_CG.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return X_CG;
}

// One glTF node below the root: a shaped scene node, or a camera on its mount.
struct GltfNode {
  std::string name;
  int scene_node = -1;  // whose pose it takes
  Eigen::Isometry3d X_NG = Eigen::Isometry3d::Identity();
  int mesh = -1;
  int camera = -1;

  Eigen::Isometry3d Pose(const std::vector<Eigen::Isometry3d>& X_WN) const {
    return X_WN[static_cast<std::size_t>(scene_node)] * X_NG;
  }
};

std::vector<GltfNode> CollectNodes(const GltfContent& c) {
  std::vector<GltfNode> nodes;
  int meshes = 0;
  for (int i = 0; i < static_cast<int>(c.scene->nodes().size()); ++i) {
    if (c.scene->node(i).shape) nodes.push_back({c.scene->node(i).name, i, {}, meshes++, -1});
  }
  for (std::size_t k = 0; k < c.cameras.size(); ++k) {
    nodes.push_back(
        {c.cameras[k].name, c.cameras[k].mount, GltfCameraInC(), -1, static_cast<int>(k)});
  }
  return nodes;
}

struct MeshAccessors {
  int positions = -1;
  int indices = -1;
};

std::vector<MeshAccessors> AddMeshes(const Scene& scene, BufferBuilder& buffer) {
  std::vector<MeshAccessors> out;
  for (const SceneNode& n : scene.nodes()) {
    if (!n.shape) continue;
    const TriangleMesh mesh = n.shape->Tessellate();
    std::vector<float> positions;
    positions.reserve(mesh.vertices.size() * 3);
    for (const Eigen::Vector3d& v : mesh.vertices) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(v[k]));
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(t[k]));
    }
    MeshAccessors a;
    a.positions = buffer.AddFloats(positions, 3, "VEC3", kArrayBuffer, true);
    a.indices = buffer.AddIndices(indices);
    out.push_back(a);
  }
  return out;
}

struct Channel {
  int node = 0;  // glTF node index
  const char* path = "translation";
  int sampler = 0;
};
struct Sampler {
  int input = 0;
  int output = 0;
};

// One translation and one rotation channel per glTF node whose pose changes over the keys.
void AddAnimation(const GltfAnimation& animation, const std::vector<GltfNode>& nodes,
                  BufferBuilder& buffer, std::vector<Sampler>* samplers,
                  std::vector<Channel>* channels) {
  std::vector<float> times(animation.times_s.begin(), animation.times_s.end());
  const int input = buffer.AddFloats(times, 1, "SCALAR", 0, true);
  for (std::size_t g = 0; g < nodes.size(); ++g) {
    const GltfNode& node = nodes[g];
    const Eigen::Isometry3d first = node.Pose(animation.X_WN.front());
    bool moves = false;
    for (const auto& key : animation.X_WN) {
      moves = moves || node.Pose(key).matrix() != first.matrix();
    }
    if (!moves) continue;
    std::vector<float> translation, rotation;
    Eigen::Quaterniond previous = Eigen::Quaterniond(first.linear()).normalized();
    for (const auto& key : animation.X_WN) {
      const Eigen::Isometry3d X = node.Pose(key);
      Eigen::Quaterniond q = Eigen::Quaterniond(X.linear()).normalized();
      // q and -q are one rotation: keep neighbours on one side so interpolation takes the
      // short way
      if (q.dot(previous) < 0) q.coeffs() = -q.coeffs();
      previous = q;
      for (int k = 0; k < 3; ++k) translation.push_back(static_cast<float>(X.translation()[k]));
      for (const double c : {q.x(), q.y(), q.z(), q.w()}) rotation.push_back(static_cast<float>(c));
    }
    const int node_index = static_cast<int>(g) + 1;  // after the root
    samplers->push_back({input, buffer.AddFloats(translation, 3, "VEC3", 0, false)});
    channels->push_back({node_index, "translation", static_cast<int>(samplers->size()) - 1});
    samplers->push_back({input, buffer.AddFloats(rotation, 4, "VEC4", 0, false)});
    channels->push_back({node_index, "rotation", static_cast<int>(samplers->size()) - 1});
  }
}

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

void WriteNodes(JsonWriter& w, const GltfContent& c, const std::vector<GltfNode>& nodes) {
  w.Key("nodes").BeginArray();
  // the root: z-up to y-up, -90 degrees about x
  w.BeginObject().Key("name").String("world").Key("rotation");
  WriteRotation(w, Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX())));
  if (!nodes.empty()) {
    w.Key("children").BeginArray();
    for (std::size_t g = 0; g < nodes.size(); ++g) w.Integer(static_cast<long long>(g) + 1);
    w.EndArray();
  }
  w.EndObject();
  for (const GltfNode& n : nodes) {
    w.BeginObject().Key("name").String(n.name);
    if (n.mesh >= 0) w.Key("mesh").Integer(n.mesh);
    if (n.camera >= 0) w.Key("camera").Integer(n.camera);
    WritePose(w, n.Pose(c.X_WN));
    w.EndObject();
  }
  w.EndArray();
}

void WriteMeshesAndMaterials(JsonWriter& w, const Scene& scene,
                             const std::vector<MeshAccessors>& meshes) {
  if (meshes.empty()) return;
  w.Key("meshes").BeginArray();
  int k = 0;
  for (const SceneNode& n : scene.nodes()) {
    if (!n.shape) continue;
    w.BeginObject().Key("name").String(n.name).Key("primitives").BeginArray().BeginObject();
    w.Key("attributes").BeginObject().Key("POSITION").Integer(meshes[k].positions).EndObject();
    w.Key("indices").Integer(meshes[k].indices);
    w.Key("material").Integer(k).Key("mode").Integer(kTriangles);
    w.EndObject().EndArray().EndObject();
    ++k;
  }
  w.EndArray();
  w.Key("materials").BeginArray();
  for (const SceneNode& n : scene.nodes()) {
    if (!n.shape) continue;
    w.BeginObject().Key("name").String(n.name + "_look");
    w.Key("pbrMetallicRoughness").BeginObject().Key("baseColorFactor").BeginArray();
    for (int c = 0; c < 3; ++c) w.Number(std::clamp(n.look.rgb[c], 0.0, 1.0));
    w.Number(1.0).EndArray();
    w.Key("metallicFactor").Number(0.0).Key("roughnessFactor").Number(0.8).EndObject();
    w.EndObject();
  }
  w.EndArray();
}

void WriteCameras(JsonWriter& w, const std::vector<GltfCamera>& cameras) {
  if (cameras.empty()) return;
  w.Key("cameras").BeginArray();
  for (const GltfCamera& c : cameras) {
    const perception::CameraModel& m = c.model;
    // the vertical field of view and the aspect of the fields of view (glTF's pixels are
    // square; a camera with fx != fy keeps its fields of view)
    const double yfov = 2.0 * std::atan(0.5 * m.height_px / m.fy());
    const double aspect = (m.width_px / m.fx()) / (m.height_px / m.fy());
    w.BeginObject().Key("name").String(c.name).Key("type").String("perspective");
    w.Key("perspective").BeginObject();
    w.Key("yfov").Number(yfov).Key("aspectRatio").Number(aspect);
    w.Key("znear").Number(0.01).Key("zfar").Number(100.0);
    w.EndObject().EndObject();
  }
  w.EndArray();
}

void WriteAnimation(JsonWriter& w, const std::string& name, const std::vector<Sampler>& samplers,
                    const std::vector<Channel>& channels) {
  if (channels.empty()) return;
  w.Key("animations").BeginArray().BeginObject().Key("name").String(name);
  w.Key("samplers").BeginArray();
  for (const Sampler& s : samplers) {
    w.BeginObject().Key("input").Integer(s.input).Key("output").Integer(s.output);
    w.Key("interpolation").String("LINEAR").EndObject();
  }
  w.EndArray().Key("channels").BeginArray();
  for (const Channel& c : channels) {
    w.BeginObject().Key("sampler").Integer(c.sampler).Key("target").BeginObject();
    w.Key("node").Integer(c.node).Key("path").String(c.path).EndObject().EndObject();
  }
  w.EndArray().EndObject().EndArray();
}

void WriteBuffers(JsonWriter& w, const BufferBuilder& buffer, GltfFormat format) {
  if (buffer.bytes().empty()) return;
  w.Key("buffers").BeginArray().BeginObject();
  w.Key("byteLength").Integer(static_cast<long long>(buffer.bytes().size()));
  if (format == GltfFormat::kText) {
    w.Key("uri").String("data:application/octet-stream;base64," + Base64(buffer.bytes()));
  }
  w.EndObject().EndArray();
  w.Key("bufferViews").BeginArray();
  for (const BufferView& v : buffer.views()) {
    w.BeginObject().Key("buffer").Integer(0);
    w.Key("byteOffset").Integer(static_cast<long long>(v.offset));
    w.Key("byteLength").Integer(static_cast<long long>(v.length));
    if (v.target != 0) w.Key("target").Integer(v.target);
    w.EndObject();
  }
  w.EndArray();
  w.Key("accessors").BeginArray();
  for (const Accessor& a : buffer.accessors()) {
    w.BeginObject().Key("bufferView").Integer(a.view);
    w.Key("componentType").Integer(a.component);
    w.Key("count").Integer(static_cast<long long>(a.count)).Key("type").String(a.type);
    if (!a.min.empty()) {
      w.Key("min").BeginArray();
      for (const double v : a.min) w.Number(v);
      w.EndArray().Key("max").BeginArray();
      for (const double v : a.max) w.Number(v);
      w.EndArray();
    }
    w.EndObject();
  }
  w.EndArray();
}

void AppendUint32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xFF);
}

// The GLB container (glTF 2.0, 4.4): header, JSON chunk padded with spaces, BIN chunk padded
// with zeros.
std::string Glb(std::string json, std::string bin) {
  json.resize((json.size() + 3) / 4 * 4, ' ');
  bin.resize((bin.size() + 3) / 4 * 4, '\0');
  const std::size_t length = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  std::string out;
  out.reserve(length);
  out += "glTF";
  AppendUint32(out, 2);
  AppendUint32(out, static_cast<std::uint32_t>(length));
  AppendUint32(out, static_cast<std::uint32_t>(json.size()));
  out += "JSON";
  out += json;
  if (!bin.empty()) {
    AppendUint32(out, static_cast<std::uint32_t>(bin.size()));
    out += std::string("BIN\0", 4);
    out += bin;
  }
  return out;
}

}  // namespace

std::optional<GltfFormat> GltfFormatForPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".glb") return GltfFormat::kBinary;
  if (ext == ".gltf") return GltfFormat::kText;
  return std::nullopt;
}

std::string GltfBytes(const GltfContent& content, GltfFormat format) {
  const std::vector<GltfNode> nodes = CollectNodes(content);
  BufferBuilder buffer;
  const std::vector<MeshAccessors> meshes = AddMeshes(*content.scene, buffer);
  std::vector<Sampler> samplers;
  std::vector<Channel> channels;
  if (content.animation && !content.animation->times_s.empty()) {
    AddAnimation(*content.animation, nodes, buffer, &samplers, &channels);
  }

  JsonWriter w;
  w.BeginObject();
  w.Key("asset").BeginObject().Key("version").String("2.0");
  w.Key("generator").String(std::string("kitchensim ") + kVersion).EndObject();
  w.Key("scene").Integer(0);
  w.Key("scenes").BeginArray().BeginObject().Key("name").String(content.scene->name());
  w.Key("nodes").BeginArray().Integer(0).EndArray().EndObject().EndArray();
  WriteNodes(w, content, nodes);
  WriteMeshesAndMaterials(w, *content.scene, meshes);
  WriteCameras(w, content.cameras);
  if (content.animation) WriteAnimation(w, content.animation->name, samplers, channels);
  WriteBuffers(w, buffer, format);
  w.EndObject();
  return format == GltfFormat::kBinary ? Glb(w.str(), buffer.bytes()) : w.str();
}

void ExportGltf(const GltfContent& content, const std::filesystem::path& path) {
  const std::optional<GltfFormat> format = GltfFormatForPath(path);
  if (!format) {
    throw InputError(path.string(), 0, "",
                     "expected a .glb (binary) or .gltf (text) file name for glTF, found '" +
                         path.extension().string() + "'");
  }
  WriteFileAtomically(path, GltfBytes(content, *format));
}

void ExportGltf(const Scene& scene, const std::vector<Eigen::Isometry3d>& X_WN,
                const std::filesystem::path& path) {
  GltfContent content;
  content.scene = &scene;
  content.X_WN = X_WN;
  ExportGltf(content, path);
}

}  // namespace kitchensim::sim
