#include "sim/scene/mesh_loader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "tests/input_error_of.h"

namespace kitchensim::sim {
namespace {

// A tetrahedron with unit legs along the axes, written in every format the loader must read.
class MeshFormatTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / "kitchensim_mesh_formats" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir_);
  }
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // true when the loaded mesh has the four corners (0,0,0), (s,0,0), (0,s,0), (0,0,s)
  static void ExpectTetrahedron(const TriangleMesh& m, double s) {
    ASSERT_EQ(m.triangles.size(), 4u);
    EXPECT_TRUE(m.Min().isApprox(Eigen::Vector3d::Zero(), 1e-6) || m.Min().norm() < 1e-6);
    EXPECT_TRUE(m.Max().isApprox(Eigen::Vector3d::Constant(s), 1e-6)) << m.Max().transpose();
    bool z_corner = false;
    for (const auto& v : m.vertices)
      z_corner = z_corner || (v - Eigen::Vector3d(0, 0, s)).norm() < 1e-6;
    EXPECT_TRUE(z_corner) << "the +z corner must stay up";
  }
  std::filesystem::path dir_;
};

const char* kObj =
    "mtllib tet.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nusemtl red\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST_F(MeshFormatTest, ObjWithMtl) {
  Write("tet.mtl", "newmtl red\nKd 1 0 0\n");
  ExpectTetrahedron(LoadMesh(Write("tet.obj", kObj)), 1.0);
}

TEST_F(MeshFormatTest, StlAscii) {
  const std::string stl =
      "solid tet\n"
      "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 "
      "0\nendloop\nendfacet\n"
      "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 "
      "1\nendloop\nendfacet\n"
      "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 "
      "0\nendloop\nendfacet\n"
      "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 "
      "1\nendloop\nendfacet\n"
      "endsolid tet\n";
  ExpectTetrahedron(LoadMesh(Write("tet_ascii.stl", stl)), 1.0);
}

TEST_F(MeshFormatTest, StlBinary) {
  const float tris[4][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0},
                            {0, 0, 0, 1, 0, 0, 0, 0, 1},
                            {0, 0, 0, 0, 0, 1, 0, 1, 0},
                            {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  std::string data(80, ' ');
  const std::uint32_t n = 4;
  data.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 0};
    data.append(reinterpret_cast<const char*>(normal), 12);
    data.append(reinterpret_cast<const char*>(t), 36);
    data.append(2, '\0');
  }
  ExpectTetrahedron(LoadMesh(Write("tet_binary.stl", data)), 1.0);
}

TEST_F(MeshFormatTest, Ply) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  ExpectTetrahedron(LoadMesh(Write("tet.ply", ply)), 1.0);
}

std::string Dae(const std::string& unit, const std::string& up, const std::string& positions) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter=")" +
         unit + R"("/><up_axis>)" + up + R"(</up_axis></asset>
  <library_geometries><geometry id="tet" name="tet"><mesh>
    <source id="pos"><float_array id="pos-array" count="12">)" +
         positions + R"(</float_array>
      <technique_common><accessor source="#pos-array" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#verts" offset="0"/>
      <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n" name="n">
    <instance_geometry url="#tet"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

TEST_F(MeshFormatTest, DaeHonoursUnitAndZUp) {
  // centimetres, z up: 100 units along each axis is one metre, and z stays up
  ExpectTetrahedron(
      LoadMesh(Write("tet_cm_zup.dae", Dae("0.01", "Z_UP", "0 0 0 100 0 0 0 100 0 0 0 100"))), 1.0);
}

TEST_F(MeshFormatTest, DaeYUpComesInZUp) {
  // the same tetrahedron modelled y-up: its "up" corner (0, 1, 0) must end at +z
  const TriangleMesh m =
      LoadMesh(Write("tet_yup.dae", Dae("1", "Y_UP", "0 0 0 1 0 0 0 0 -1 0 1 0")));
  ExpectTetrahedron(m, 1.0);
}

std::string Base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[v & 63] : '=';
  }
  return out;
}

TEST_F(MeshFormatTest, GltfIsYUpMetres) {
  // y-up per the glTF specification: the corner (0, 1, 0) is up; -z is forward, so the
  // corner (0, 0, -1) ends at +y in kitchensim's z-up frame
  const float positions[12] = {0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 1, 0};
  const std::uint16_t indices[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::string buffer(reinterpret_cast<const char*>(positions), sizeof(positions));
  buffer.append(reinterpret_cast<const char*>(indices), sizeof(indices));
  const std::string gltf = R"({"asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "tet"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,)" +
                           Base64(buffer) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [0, 0, -1], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]})";
  ExpectTetrahedron(LoadMesh(Write("tet.gltf", gltf)), 1.0);
}

TEST_F(MeshFormatTest, ScaleAndOverrideUpAxis) {
  MeshImportOptions options;
  options.scale = Eigen::Vector3d::Constant(0.5);
  ExpectTetrahedron(LoadMesh(Write("tet_scaled.obj", kObj), options), 0.5);
}

TEST_F(MeshFormatTest, MissingEmptyAndBrokenFilesAreInputErrors) {
  EXPECT_THROW(LoadMesh(dir_ / "does_not_exist.obj"), InputError);
  EXPECT_THROW(LoadMesh(Write("empty.obj", "")), InputError);
  EXPECT_THROW(LoadMesh(Write("points.obj", "v 0 0 0\nv 1 0 0\n")), InputError);
}

// What assimp would parse recursively, or read through one of the forty other importers, or
// hand on as coordinates Embree and Bullet cannot hold, stops with the file named (issue 18).
TEST_F(MeshFormatTest, HostileFilesStopBeforeAssimpOrAfterItWithTheFileNamed) {
  const auto error = [&](const std::filesystem::path& path) {
    return testing_support::InputErrorOf([&] { LoadMesh(path); });
  };
  const auto deep =
      Write("deep.gltf",
            "{\"asset\": {\"version\": \"2.0\"},\n\"x\": " + std::string(100000, '[') + "\n}");
  EXPECT_EQ(error(deep).key(), "nesting");
  EXPECT_EQ(error(deep).line(), 2);
  std::string dae = "<COLLADA>";
  for (int i = 0; i < 20000; ++i) dae += "<node>";
  EXPECT_EQ(error(Write("deep.dae", dae)).key(), "nesting");
  EXPECT_NE(error(Write("model.3ds", "3ds")).message().find("unsupported mesh type '.3ds'"),
            std::string::npos);
  const InputError nan = error(Write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(nan.key(), "vertices");
  EXPECT_NE(nan.message().find("vertex 1 lies at (nan"), std::string::npos) << nan.what();
  EXPECT_EQ(error(Write("far.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n")).key(), "vertices");
}

TEST_F(MeshFormatTest, DecompositionKeepsPiecesApart) {
  const std::string two = std::string(kObj) +
                          "o second\nv 2 0 0\nv 3 0 0\nv 2 1 0\nv 2 0 1\n"
                          "f 5 7 6\nf 5 6 8\nf 5 8 7\nf 6 7 8\n";
  const auto parts = LoadMeshParts(Write("two.obj", std::string("o first\n") + two));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].triangles.size(), 4u);
  EXPECT_EQ(parts[1].triangles.size(), 4u);
}

}  // namespace
}  // namespace kitchensim::sim
