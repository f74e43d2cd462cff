#include "sim/scene/scene_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "common/input_error.h"

namespace kitchensim::sim {
namespace {

class SceneLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test: ctest runs the tests of this binary in parallel processes
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() / "kitchensim_scene_loader" /
           (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "cycle_b.yaml") << "nodes:\n  - include: cyclic_include.yaml\n";
    std::ofstream(dir_ / "empty.obj") << "";
    std::ofstream(dir_ / "nan.obj") << "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir_ / "far.obj") << "v 0 0 0\nv 1e9 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir_ / "model.3ds") << "not a mesh kitchensim reads";
  }
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  Scene Load(const std::filesystem::path& path) { return LoadScene(path, meshes_); }
  std::filesystem::path dir_;
  MeshCache meshes_;
};

TEST_F(SceneLoaderTest, EveryShapeTypeAndNestedPoses) {
  Write("tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const auto path = Write("shapes.yaml", R"(
name: shapes
nodes:
  - name: base
    pose: {xyz: [1, 0, 0], rpy_deg: [0, 0, 90]}
    shape: {box: [1, 2, 3]}
    children:
      - name: ball
        pose: {xyz: [1, 0, 0]}
        shape: {sphere: 0.1}
        body: {type: dynamic, mass: 2}
      - name: can
        pose: {xyz: [0, 1, 0], quat: [1, 0, 0, 0]}
        shape: {cylinder: {radius: 0.03, length: 0.1}}
      - name: pill
        shape: {capsule: {radius: 0.02, length: 0.05}}
        body: {type: kinematic}
      - name: tet
        shape: {mesh: {file: tet.obj, scale: 0.1}}
        body: {type: dynamic, mass: 0.1, inertia: [0.001, 0.001, 0.001]}
        look: {rgb: [1, 0, 0]}
        acoustic: plastic
        tags: [graspable]
)");
  const Scene scene = Load(path);
  ASSERT_EQ(scene.nodes().size(), 5u);
  const int ball = *scene.Find("ball");
  // base rotated 90 degrees about z: its +x child lands at world +y
  EXPECT_TRUE(
      scene.initial_world_poses()[ball].translation().isApprox(Eigen::Vector3d(1, 1, 0), 1e-12));
  EXPECT_EQ(scene.node(ball).shape->kind, Shape::Kind::kSphere);
  EXPECT_DOUBLE_EQ(scene.node(ball).body->mass_kg, 2.0);
  EXPECT_EQ(scene.node(*scene.Find("can")).shape->kind, Shape::Kind::kCylinder);
  EXPECT_EQ(scene.node(*scene.Find("pill")).shape->kind, Shape::Kind::kCapsule);
  const SceneNode& tet = scene.node(*scene.Find("tet"));
  EXPECT_EQ(tet.shape->kind, Shape::Kind::kMesh);
  EXPECT_NEAR(tet.shape->mesh->Max().z(), 0.1, 1e-12);
  EXPECT_EQ(tet.acoustic, AcousticMaterial::kPlastic);
  EXPECT_TRUE(tet.HasTag("graspable"));
  EXPECT_EQ(scene.BodyOwner(*scene.Find("can")), -1) << "the base has no body: static geometry";
}

TEST_F(SceneLoaderTest, IncludesInsertNodesUnderTheirParent) {
  Write("props.yaml",
        "nodes:\n  - name: cup\n    shape: {sphere: 0.04}\n    pose: {xyz: [0, 0, 1]}\n");
  const auto path = Write("with_include.yaml", R"(
nodes:
  - name: table
    pose: {xyz: [2, 0, 0]}
    children:
      - include: props.yaml
)");
  const Scene scene = Load(path);
  const int cup = *scene.Find("cup");
  EXPECT_EQ(scene.node(cup).parent, *scene.Find("table"));
  EXPECT_TRUE(scene.initial_world_poses()[cup].translation().isApprox(Eigen::Vector3d(2, 0, 1)));
}

TEST_F(SceneLoaderTest, TheDefaultKitchenLoads) {
  const Scene scene = LoadScene(
      std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml", meshes_);
  int graspable = 0;
  std::set<std::string> kinds;
  for (const auto& n : scene.nodes()) {
    if (!n.HasTag("graspable")) continue;
    ++graspable;
    ASSERT_TRUE(n.body && n.body->type == BodySpec::Type::kDynamic) << n.name;
    EXPECT_GT(n.body->mass_kg, 0.1) << n.name;
    EXPECT_LT(n.body->mass_kg, 1.0) << n.name;
    EXPECT_NE(n.acoustic, AcousticMaterial::kNone) << n.name;
    for (const auto& t : n.tags) {
      if (t != "graspable" && t != "target") kinds.insert(t);
    }
  }
  EXPECT_GE(graspable, 8);
  EXPECT_GE(kinds.size(), 5u);
  for (const char* required : {"floor", "counter", "table", "shelf", "stove", "pan", "microwave",
                               "sink", "cupboard", "wall_left"}) {
    EXPECT_TRUE(scene.Find(required).has_value()) << required;
  }
}

// Every malformed scene is an InputError naming the file and a line.
struct BadScene {
  const char* label;
  const char* yaml;
  int line;  // expected line, 0 = any positive line
};

class MalformedSceneTest : public SceneLoaderTest,
                           public ::testing::WithParamInterface<BadScene> {};

TEST_P(MalformedSceneTest, GivesFileLineAndKey) {
  const BadScene& bad = GetParam();
  const auto path = Write(std::string(bad.label) + ".yaml", bad.yaml);
  try {
    Load(path);
    FAIL() << bad.label << " loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    if (bad.line > 0) {
      EXPECT_EQ(e.line(), bad.line) << e.what();
    } else {
      EXPECT_GT(e.line(), 0) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, MalformedSceneTest,
    ::testing::Values(
        BadScene{"syntax", "nodes:\n  - name: a\n    pose: {xyz: [0, 0\n", 0},
        BadScene{"unknown_key", "nodes:\n  - name: a\n    colour: red\n", 3},
        BadScene{"wrong_type", "nodes:\n  - name: a\n    shape: {sphere: big}\n", 3},
        BadScene{
            "negative_mass",
            "nodes:\n  - name: a\n    shape: {sphere: 0.1}\n    body: {type: dynamic, mass: -1}\n",
            4},
        BadScene{"missing_mass",
                 "nodes:\n  - name: a\n    shape: {sphere: 0.1}\n    body: {type: dynamic}\n", 4},
        BadScene{"nan_pose", "nodes:\n  - name: a\n    pose: {xyz: [0, .nan, 0]}\n", 3},
        BadScene{"missing_mesh", "nodes:\n  - name: a\n    shape: {mesh: {file: nowhere.obj}}\n",
                 3},
        BadScene{"empty_mesh", "nodes:\n  - name: a\n    shape: {mesh: {file: empty.obj}}\n", 3},
        BadScene{"duplicate_name", "nodes:\n  - name: a\n  - name: a\n", 3},
        BadScene{"zero_size", "nodes:\n  - name: a\n    shape: {box: [1, 0, 1]}\n", 3},
        BadScene{"two_shapes", "nodes:\n  - name: a\n    shape: {box: [1, 1, 1], sphere: 1}\n", 3},
        BadScene{"bad_body_type",
                 "nodes:\n  - name: a\n    shape: {sphere: 1}\n    body: {type: floating}\n", 4},
        BadScene{"unknown_material", "nodes:\n  - name: a\n    acoustic: jelly\n", 3},
        BadScene{"colour_range", "nodes:\n  - name: a\n    look: {rgb: [2, 0, 0]}\n", 3},
        BadScene{"friction_negative",
                 "nodes:\n  - name: a\n    shape: {sphere: 1}\n    body: {friction: -0.5}\n", 4},
        BadScene{"zero_quaternion", "nodes:\n  - name: a\n    pose: {quat: [0, 0, 0, 0]}\n", 3},
        BadScene{"two_rotations",
                 "nodes:\n  - name: a\n    pose: {rpy: [0, 0, 0], quat: [1, 0, 0, 0]}\n", 3},
        BadScene{"cyclic_include", "nodes:\n  - include: cycle_b.yaml\n", 0},
        BadScene{"missing_include", "nodes:\n  - include: nowhere.yaml\n", 2},
        BadScene{"missing_nodes", "name: x\n", 1},
        BadScene{"dynamic_without_shape",
                 "nodes:\n  - name: a\n    body: {type: dynamic, mass: 1}\n", 2},
        BadScene{"bad_inertia",
                 "nodes:\n  - name: a\n    shape: {sphere: 1}\n    body: {type: dynamic, mass: 1, "
                 "inertia: [1, 1, 5]}\n",
                 4},
        BadScene{"missing_urdf", "nodes: []\nrobots:\n  - {name: r, urdf: nowhere.urdf}\n", 3},
        // physically meaningless or beyond the solver and renderer (issue 18)
        BadScene{"gravity_1e12", "gravity: [0, 0, -1e12]\nnodes: []\n", 1},
        BadScene{"light_negative_colour",
                 "nodes:\n  - name: lamp\n    light: {type: point, rgb: [1, -0.5, 1]}\n", 3},
        BadScene{"mass_of_a_ship",
                 "nodes:\n  - name: a\n    shape: {sphere: 0.1}\n    body: {type: dynamic, mass: "
                 "1e9}\n",
                 4},
        BadScene{
            "inertia_far_below_mass_and_size",
            "nodes:\n  - name: a\n    shape: {box: [0.1, 0.1, 0.1]}\n    body: {type: dynamic, "
            "mass: 1000, inertia: [1e-12, 1e-12, 1e-12]}\n",
            2},
        BadScene{
            "inertia_above_any_mass_distribution",
            "nodes:\n  - name: a\n    shape: {box: [0.1, 0.1, 0.1]}\n    body: {type: dynamic, "
            "mass: 1, inertia: [10, 10, 10]}\n",
            2},
        BadScene{"size_of_a_city", "nodes:\n  - name: a\n    shape: {box: [1e5, 1, 1]}\n", 3},
        BadScene{"position_far_away", "nodes:\n  - name: a\n    pose: {xyz: [1e7, 0, 0]}\n", 3},
        BadScene{"duplicate_key", "nodes:\n  - name: a\n    name: b\n", 3},
        BadScene{"nested_too_deep",
                 "nodes: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["
                 "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]\n",
                 1},
        BadScene{"mesh_with_nan_vertex",
                 "nodes:\n  - name: a\n    shape: {mesh: {file: nan.obj}}\n", 3},
        BadScene{"mesh_far_away", "nodes:\n  - name: a\n    shape: {mesh: {file: far.obj}}\n", 3},
        BadScene{"mesh_of_another_format",
                 "nodes:\n  - name: a\n    shape: {mesh: {file: model.3ds}}\n", 3}),
    [](const ::testing::TestParamInfo<BadScene>& info) { return std::string(info.param.label); });

}  // namespace
}  // namespace kitchensim::sim
