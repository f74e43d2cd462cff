#include "common/robot_description.h"

#include <gtest/gtest.h>

#include <fstream>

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
  // elsewhere: only the search path finds the package
  std::ofstream(root / "elsewhere/r.urdf") << urdf;
  EXPECT_THROW(LoadRobotDescription(root / "elsewhere/r.urdf"), InputError);
  const RobotDescription found = LoadRobotDescription(root / "elsewhere/r.urdf", {root});
  EXPECT_EQ(found.links[0].visuals[0].geometry.mesh_file,
            (root / "my_robot/meshes/body.stl").lexically_normal());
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
