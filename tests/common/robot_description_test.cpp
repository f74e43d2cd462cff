#include "common/robot_description.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <optional>

#include "common/input_error.h"
#include "tests/common/bad_urdfs.h"

namespace kitchensim {
namespace {

namespace fs = std::filesystem;
const fs::path kIiwa = fs::path(KITCHENSIM_SHARED_DIR) / "data/robots/kuka_iiwa/model.urdf";
const fs::path kBanana = fs::path(KITCHENSIM_SHARED_DIR) / "data/objects/YcbBanana/model.urdf";

TEST(RobotDescriptionTest, LoadsTheIiwaWithItsMeshes) {
  const RobotDescription robot = LoadRobotDescription(kIiwa);
  EXPECT_EQ(robot.name, "lbr_iiwa");
  EXPECT_EQ(robot.root_link, "lbr_iiwa_link_0");
  ASSERT_EQ(robot.links.size(), 8u);
  ASSERT_EQ(robot.joints.size(), 7u);
  for (const LinkDescription& link : robot.links) {
    ASSERT_EQ(link.visuals.size(), 1u) << link.name;
    ASSERT_EQ(link.collisions.size(), 1u) << link.name;
    EXPECT_TRUE(fs::is_regular_file(link.visuals[0].geometry.mesh_file));
    EXPECT_EQ(link.collisions[0].mesh_file.extension(), ".stl");
  }
  // joint 2's origin rpy = (pi/2, 0, pi) and limits as written
  const JointDescription& j2 = robot.joints[1];
  EXPECT_EQ(j2.name, "lbr_iiwa_joint_2");
  EXPECT_EQ(j2.line, 114);  // where the iiwa file has it
  EXPECT_NEAR(j2.limits.upper, 2.09439510239, 1e-12);
  EXPECT_NEAR(j2.limits.effort, 300.0, 0.0);
  EXPECT_NEAR(j2.X_PJ.translation().z(), 0.2025, 1e-12);
  EXPECT_TRUE(j2.X_PJ.linear().col(2).isApprox(Eigen::Vector3d(0, 1, 0), 1e-9));
  // the base's named material colour reaches the visual
  ASSERT_TRUE(robot.links[0].visuals[0].rgba);
  EXPECT_NEAR((*robot.links[0].visuals[0].rgba)[0], 0.2, 1e-6);  // urdfdom keeps colours as float
}

TEST(RobotDescriptionTest, LoadsTheBananaAsASingleLinkProp) {
  const RobotDescription robot = LoadRobotDescription(kBanana);
  ASSERT_EQ(robot.links.size(), 1u);
  EXPECT_TRUE(robot.joints.empty());
  ASSERT_TRUE(robot.links[0].inertial);
  EXPECT_NEAR(robot.links[0].inertial->mass, 0.066, 1e-12);
  EXPECT_EQ(robot.links[0].collisions[0].mesh_file.filename(), "collision_vhacd.obj");
}

TEST(RobotDescriptionTest, ResolvesPackageUrisThroughTheSearchPathAndTheRosLayout) {
  const fs::path root = fs::path(::testing::TempDir()) / "kitchensim_arm_package_uris";
  fs::remove_all(root);
  fs::create_directories(root / "my_robot/meshes");
  fs::create_directories(root / "my_robot/urdf");
  fs::create_directories(root / "elsewhere");
  std::ofstream(root / "my_robot/meshes/body.stl") << "solid body\nendsolid body\n";
  const std::string urdf = R"(<robot name="r">
  <link name="base">
    <visual><geometry><mesh filename="package://my_robot/meshes/body.stl"/></geometry></visual>
  </link>
</robot>
)";
  // ROS layout: the URDF lives in my_robot/urdf, the package folder is found among its ancestors
  std::ofstream(root / "my_robot/urdf/r.urdf") << urdf;
  const RobotDescription ros = LoadRobotDescription(root / "my_robot/urdf/r.urdf");
  EXPECT_EQ(ros.links[0].visuals[0].geometry.mesh_file,
            (root / "my_robot/meshes/body.stl").lexically_normal());
  // elsewhere, in another tree: only the search path finds the package
  const fs::path other = fs::path(::testing::TempDir()) / "kitchensim_arm_package_elsewhere";
  fs::remove_all(other);
  fs::create_directories(other);
  std::ofstream(other / "r.urdf") << urdf;
  EXPECT_THROW(LoadRobotDescription(other / "r.urdf"), InputError);
  const RobotDescription found = LoadRobotDescription(other / "r.urdf", {root});
  EXPECT_EQ(found.links[0].visuals[0].geometry.mesh_file,
            (root / "my_robot/meshes/body.stl").lexically_normal());
}

// A Franka-Panda-like arm as pybullet_data ships it: its URDF names its meshes
// package://meshes/..., which no ROS package provides; PyBullet reads them relative to the
// URDF's folder (and its parents).
std::string PandaLikeUrdf(const std::string& mesh_prefix) {
  std::string links;
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i);
    links += "  <link name=\"panda_link" + n +
             "\">\n"
             "    <inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
             "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>\n"
             "    <visual><geometry><mesh filename=\"" +
             mesh_prefix + "visual/link" + n +
             ".obj\"/></geometry></visual>\n"
             "    <collision><geometry><mesh filename=\"" +
             mesh_prefix + "collision/link" + n + ".obj\"/></geometry></collision>\n  </link>\n";
  }
  std::string joints;
  for (int i = 1; i < 3; ++i) {
    joints +=
        "  <joint name=\"panda_joint" + std::to_string(i) +
        "\" type=\"revolute\">\n"
        "    <parent link=\"panda_link" +
        std::to_string(i - 1) + "\"/><child link=\"panda_link" + std::to_string(i) +
        "\"/>\n    <origin xyz=\"0 0 0.333\"/><axis xyz=\"0 0 1\"/>\n"
        "    <limit lower=\"-2.9\" upper=\"2.9\" effort=\"87\" velocity=\"2.1\"/>\n  </joint>\n";
  }
  return "<?xml version=\"1.0\"?>\n<robot name=\"panda\">\n" + links + joints + "</robot>\n";
}

void WriteMeshes(const fs::path& meshes) {
  for (const char* kind : {"visual", "collision"}) {
    fs::create_directories(meshes / kind);
    for (int i = 0; i < 3; ++i) {
      std::ofstream(meshes / kind / ("link" + std::to_string(i) + ".obj"))
          << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\n";
    }
  }
}

class PackageUriTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / "kitchensim_package_uri" /
            ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(root_);
    fs::create_directories(root_);
    if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) saved_ = ros;
    ::unsetenv("ROS_PACKAGE_PATH");
  }
  void TearDown() override {
    if (saved_) {
      ::setenv("ROS_PACKAGE_PATH", saved_->c_str(), 1);
    } else {
      ::unsetenv("ROS_PACKAGE_PATH");
    }
    fs::remove_all(root_);
  }
  fs::path Write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }
  fs::path root_;
  std::optional<std::string> saved_;
};

TEST_F(PackageUriTest, PyBulletsFallbackFindsPackageMeshesBesideTheUrdf) {
  // pybullet_data's layout: franka_panda/panda.urdf beside franka_panda/meshes/
  WriteMeshes(root_ / "franka_panda/meshes");
  const fs::path urdf =
      Write(root_ / "franka_panda/panda.urdf", PandaLikeUrdf("package://meshes/"));
  const RobotDescription robot = LoadRobotDescription(urdf);
  EXPECT_EQ(robot.links[1].collisions[0].mesh_file,
            (root_ / "franka_panda/meshes/collision/link1.obj").lexically_normal());
  // and from a folder below: the URDF's parents are looked in too
  const fs::path deeper =
      Write(root_ / "franka_panda/urdf/panda.urdf", PandaLikeUrdf("package://meshes/"));
  EXPECT_EQ(LoadRobotDescription(deeper).links[2].visuals[0].geometry.mesh_file,
            (root_ / "franka_panda/meshes/visual/link2.obj").lexically_normal());
}

TEST_F(PackageUriTest, RosPackagePathAndThePackagePathFindAPackage) {
  // a catkin workspace: src/franka_ros/franka_description/package.xml, two levels down
  const fs::path package = root_ / "ws/src/franka_ros/franka_description";
  Write(package / "package.xml", "<package><name>franka_description</name></package>\n");
  WriteMeshes(package / "meshes");
  const fs::path urdf =
      Write(root_ / "robots/panda.urdf", PandaLikeUrdf("package://franka_description/meshes/"));
  EXPECT_THROW(LoadRobotDescription(urdf), InputError);
  ::setenv("ROS_PACKAGE_PATH",
           ((root_ / "nowhere").string() + ":" + (root_ / "ws/src").string()).c_str(), 1);
  EXPECT_EQ(LoadRobotDescription(urdf).links[0].visuals[0].geometry.mesh_file,
            (package / "meshes/visual/link0.obj").lexically_normal());
  // --package-path (the search path) names the folder that holds the package
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_EQ(LoadRobotDescription(urdf, {root_ / "ws/src/franka_ros"})
                .links[0]
                .visuals[0]
                .geometry.mesh_file,
            (package / "meshes/visual/link0.obj").lexically_normal());
}

TEST_F(PackageUriTest, AMissingMeshNamesEveryPlaceLooked) {
  const fs::path urdf = Write(root_ / "robots/arm/panda.urdf", PandaLikeUrdf("package://meshes/"));
  ::setenv("ROS_PACKAGE_PATH", (root_ / "ros").string().c_str(), 1);
  try {
    LoadRobotDescription(urdf, {root_ / "given"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.key(), "link[panda_link0].visual.geometry.mesh.filename") << m;
    for (const fs::path& place :
         {root_ / "given/meshes/visual/link0.obj", root_ / "ros/meshes/visual/link0.obj",
          root_ / "robots/arm/meshes/visual/link0.obj", root_ / "robots/meshes/visual/link0.obj",
          root_ / "meshes/visual/link0.obj", root_ / "robots/arm/visual/link0.obj"}) {
      EXPECT_NE(m.find(place.lexically_normal().string()), std::string::npos)
          << place << " not named in: " << m;
    }
  }
}

// What a call printed on the process's own stderr (console_bridge's default printer writes
// there, not to any stream of ours).
template <typename F>
std::string ProcessStderrOf(F&& call) {
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  const fs::path file = fs::path(::testing::TempDir()) / "kitchensim_stderr.txt";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::dup2(fd, STDERR_FILENO);
  ::close(fd);
  call();
  std::fflush(stderr);
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(RobotDescriptionTest, UrdfdomsWarningsAreKeptOnceWithoutItsSourceLines) {
  // a visual naming a material nobody defines: urdfdom warns twice, each time with "at line 84
  // in ./urdf_parser/src/model.cpp", and carries on
  const fs::path file = fs::path(::testing::TempDir()) / "kitchensim_urdfdom_warning.urdf";
  std::ofstream(file) << R"(<robot name="r">
  <link name="a">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="paint"/></visual>
  </link>
</robot>
)";
  RobotDescription robot;
  const std::string printed = ProcessStderrOf([&] { robot = LoadRobotDescription(file); });
  EXPECT_EQ(printed, "") << "urdfdom printed on its own";
  EXPECT_EQ(robot.warnings, std::vector<std::string>{"link 'a' material 'paint' undefined."});

  // a file urdfdom rejects says why, in the error, not above it
  const fs::path bad = fs::path(::testing::TempDir()) / "kitchensim_urdfdom_error.urdf";
  std::ofstream(bad) << R"(<robot name="r" version="2.0">
  <link name="a"/>
</robot>
)";
  std::string message;
  const std::string printed_bad = ProcessStderrOf([&] {
    try {
      LoadRobotDescription(bad);
    } catch (const InputError& e) {
      message = e.what();
    }
  });
  EXPECT_EQ(printed_bad, "");
  EXPECT_NE(message.find("urdfdom rejected the robot description: Invalid 'version' specified"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find("urdf_parser/src"), std::string::npos) << message;
}

// Names are read as urdfdom's XML reader reads them: the predefined entities and character
// references decoded; an '&' that starts neither is an error at its line (it crashed: urdfdom
// had no link of the name kitchensim read).
TEST(RobotDescriptionTest, EntitiesInNamesAreDecodedAsUrdfdomDecodesThem) {
  const fs::path file = fs::path(::testing::TempDir()) / "kitchensim_entities.urdf";
  std::ofstream(file) << R"(<robot name="r">
  <link name="R&amp;D"/>
  <link name="arm&#95;link&#x31;"/>
  <joint name="j&lt;1&gt;" type="fixed"><parent link="R&amp;D"/><child link="arm_link1"/></joint>
</robot>
)";
  const RobotDescription robot = LoadRobotDescription(file);
  ASSERT_EQ(robot.links.size(), 2u);
  EXPECT_EQ(robot.links[0].name, "R&D");
  EXPECT_EQ(robot.links[1].name, "arm_link1");
  ASSERT_EQ(robot.joints.size(), 1u);
  EXPECT_EQ(robot.joints[0].name, "j<1>");

  const fs::path bare = fs::path(::testing::TempDir()) / "kitchensim_bare_ampersand.urdf";
  std::ofstream(bare) << "<robot name=\"r\">\n  <link name=\"R&D\"/>\n</robot>\n";
  try {
    LoadRobotDescription(bare);
    ADD_FAILURE() << "a bare '&' in a name was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("&amp;"), std::string::npos) << e.what();
  }
}

class BadUrdfTest : public ::testing::TestWithParam<testing_support::BadUrdf> {};

TEST_P(BadUrdfTest, IsAnInputErrorNamingTheFileLineAndKey) {
  const testing_support::BadUrdf& bad = GetParam();
  const fs::path file = testing_support::WriteBadUrdf(bad, "kitchensim_arm_bad_urdf");
  try {
    LoadRobotDescription(file);
    FAIL() << "no error for " << bad.name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), bad.line) << e.what();
    EXPECT_EQ(e.key(), bad.key) << e.what();
    EXPECT_NE(e.message().find(bad.message_part), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, BadUrdfTest, ::testing::ValuesIn(testing_support::BadUrdfs()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace kitchensim
