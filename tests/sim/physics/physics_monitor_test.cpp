#include "sim/physics/physics_monitor.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "sim/physics/bullet_world.h"
#include "sim/physics/physics_world.h"
#include "sim/robot/robot_articulation.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::sim {
namespace {

// A 4 m x 4 m room 3 m high (floor slab 0.1 m thick, top at z = 0) with a mug and two boxes.
constexpr const char* kRoom = R"(
nodes:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shape: {box: [4, 4, 0.1]}
    body: {type: static}
  - name: ceiling
    pose: {xyz: [0, 0, 3.05]}
    shape: {box: [4, 4, 0.1]}
    body: {type: static}
  - name: mug
    pose: {xyz: [0, 0, 0.5]}
    shape: {cylinder: {radius: 0.04, length: 0.095}}
    body: {type: dynamic, mass: 0.3}
  - name: box_a
    pose: {xyz: [1, 1, 0.1]}
    shape: {box: [0.2, 0.2, 0.2]}
    body: {type: dynamic, mass: 1}
  - name: box_b
    pose: {xyz: [1.02, 1, 0.1]}
    shape: {box: [0.2, 0.2, 0.2]}
    body: {type: dynamic, mass: 1}
)";

class PhysicsMonitorTest : public ::testing::Test {
 protected:
  // Steps until the monitor reports or `seconds` pass; the fault, if any.
  static std::optional<PhysicsFault> Run(PhysicsWorld& world, PhysicsMonitor& monitor,
                                         double seconds) {
    while (world.time() < seconds) {
      world.Step();
      if (auto fault = monitor.Check()) return fault;
    }
    return std::nullopt;
  }
  Scene Load(const std::string& text) { return LoadSceneFromString(text, "room.yaml", meshes_); }
  int Node(const Scene& scene, const char* name) { return *scene.Find(name); }
  MeshCache meshes_;
};

TEST_F(PhysicsMonitorTest, TheRoomIsTheBoxOfTheStaticGeometry) {
  const Scene scene = Load(kRoom);
  PhysicsWorld world(scene, PhysicsConfig{});
  PhysicsMonitor monitor(world);
  ASSERT_TRUE(monitor.room().has_value());
  EXPECT_NEAR(monitor.room()->min().z(), -0.1, 1e-9);
  EXPECT_NEAR(monitor.room()->max().z(), 3.1, 1e-9);
}

TEST_F(PhysicsMonitorTest, BodiesFallingRestingAndCollidingAreNoFault) {
  // box_b overlaps box_a by 2 cm in x: a small overlap the solver resolves gently
  const Scene scene = Load(kRoom);
  PhysicsWorld world(scene, PhysicsConfig{});
  PhysicsMonitor monitor(world);
  world.SetBodyState(Node(scene, "mug"), scene.initial_world_poses()[Node(scene, "mug")],
                     Eigen::Vector3d(1, 0, -3), Eigen::Vector3d(0, 5, 0));
  const auto fault = Run(world, monitor, 3.0);
  EXPECT_FALSE(fault.has_value()) << fault->reason;
}

TEST_F(PhysicsMonitorTest, ABodyBelowTheFloorIsAFault) {
  const Scene scene = Load(kRoom);
  PhysicsWorld world(scene, PhysicsConfig{});
  PhysicsMonitor monitor(world);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, -1.9e6);  // where a tunnelling body was found
  world.SetBodyState(Node(scene, "mug"), X, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const auto fault = Run(world, monitor, 1.0);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, PhysicsFault::Kind::kBelowFloor);
  EXPECT_EQ(std::string(fault->kind_name()), "below_floor");
  EXPECT_EQ(fault->node, "mug");
  EXPECT_NE(fault->reason.find("mug is below the floor"), std::string::npos) << fault->reason;
}

TEST_F(PhysicsMonitorTest, ABodyOutsideTheRoomIsAFault) {
  const Scene scene = Load(kRoom);
  PhysicsWorld world(scene, PhysicsConfig{});
  PhysicsMonitor monitor(world);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(9, 0, 1);  // 7 m beyond the room's side
  world.SetBodyState(Node(scene, "mug"), X, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const auto fault = Run(world, monitor, 1.0);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, PhysicsFault::Kind::kOutsideRoom);
  EXPECT_NEAR(fault->value, 7.0, 0.01);
}

TEST_F(PhysicsMonitorTest, ASpeedAboveTheLimitIsAFault) {
  const Scene scene = Load(kRoom);
  PhysicsWorld world(scene, PhysicsConfig{});
  PhysicsMonitor monitor(world);
  world.SetBodyState(Node(scene, "mug"), scene.initial_world_poses()[Node(scene, "mug")],
                     Eigen::Vector3d(0, 1e3, 0), Eigen::Vector3d::Zero());
  const auto fault = Run(world, monitor, 1.0);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, PhysicsFault::Kind::kTooFast);
  EXPECT_NEAR(fault->value, 1e3, 1.0);
  EXPECT_NE(fault->reason.find("above the limit of 50 m/s"), std::string::npos) << fault->reason;
}

TEST_F(PhysicsMonitorTest, ANonFinitePoseIsAFault) {
  const Scene scene = Load(kRoom);
  PhysicsWorld world(scene, PhysicsConfig{});
  PhysicsMonitor monitor(world);
  world.SetBodyState(Node(scene, "mug"), scene.initial_world_poses()[Node(scene, "mug")],
                     Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::Zero());
  const auto fault = Run(world, monitor, 1.0);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, PhysicsFault::Kind::kNonFinitePose);
  EXPECT_EQ(fault->node, "mug");
}

TEST_F(PhysicsMonitorTest, EnergyFromNowhereIsAFault) {
  // what a solver blow-up does: a resting box suddenly spins at 500 rad/s (below the spin limit)
  // with nothing having touched it; its 830 J of kinetic energy came from nowhere
  const Scene scene = Load(kRoom);
  PhysicsWorld world(scene, PhysicsConfig{});
  PhysicsMonitor monitor(world);
  ASSERT_FALSE(Run(world, monitor, 0.5).has_value());
  const int k = world.bullet().body_of_node[Node(scene, "box_a")];
  world.bullet().bodies[k].body->setAngularVelocity(btVector3(0, 0, 500));
  const auto fault = Run(world, monitor, 1.0);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, PhysicsFault::Kind::kEnergyGain) << fault->reason;
  EXPECT_EQ(fault->node, "box_a");
  EXPECT_GT(fault->value, 500.0);
  EXPECT_NE(fault->reason.find("without work done"), std::string::npos) << fault->reason;
}

TEST_F(PhysicsMonitorTest, APlacedBodysEnergyIsTheDisturbancesNotAFault) {
  const Scene scene = Load(kRoom);
  PhysicsWorld world(scene, PhysicsConfig{});
  PhysicsMonitor monitor(world);
  ASSERT_FALSE(Run(world, monitor, 0.5).has_value());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(-1, -1, 2.5);  // lifted 2.5 m and thrown: 30 J
  world.SetBodyState(Node(scene, "box_a"), X, Eigen::Vector3d(1, 0, 3), Eigen::Vector3d::Zero());
  const auto fault = Run(world, monitor, 3.0);
  EXPECT_FALSE(fault.has_value()) << fault->reason;
}

// The default robot standing in the room, held in its zero configuration by its motors.
class RobotMonitorTest : public PhysicsMonitorTest {
 protected:
  Scene RobotRoom() {
    const std::filesystem::path urdf =
        std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets/robots/kitchen_robot.urdf";
    return Load(std::string(kRoom) + "robots:\n  - name: robot\n    urdf: " + urdf.string() +
                "\n    sensors: " + (urdf.parent_path() / "kitchen_robot_sensors.yaml").string() +
                "\n    pose: {xyz: [-1, -1, 0]}\n");
  }
  // The multibody link of a joint (the articulation hides Bullet), for a test's blow-up.
  static int LinkOfJoint(const btMultiBody& mb, const char* joint) {
    for (int k = 0; k < mb.getNumLinks(); ++k) {
      if (mb.getLink(k).m_jointName && std::strcmp(mb.getLink(k).m_jointName, joint) == 0) return k;
    }
    return -1;
  }
};

// Driving the robot as a task does is no fault: the gripper closed on nothing and held closed,
// and a joint driven into its stop (the drive pushes it a few mrad beyond, see PhysicsLimits).
TEST_F(RobotMonitorTest, ARobotDrivenIntoItsStopsIsNoFault) {
  const Scene scene = RobotRoom();
  PhysicsWorld world(scene, PhysicsConfig{});
  auto robots = PlaceSceneRobots(world);
  RobotArticulation& robot = *robots.front();
  PhysicsMonitor monitor(world);
  robot.CommandGripper(0.08, 40.0);
  ASSERT_FALSE(Run(world, monitor, 1.0).has_value());
  robot.CommandGripper(0.0, 40.0);
  const int elbow = *robot.JointIndex("arm_joint4");
  robot.CommandJoint(elbow, 2.5, 0.0, 1e9);  // beyond its 2.09 rad limit
  const auto fault = Run(world, monitor, 3.0);
  EXPECT_FALSE(fault.has_value()) << fault->reason;
  EXPECT_NEAR(robot.positions()[elbow], 2.0944, 0.05);
  EXPECT_NEAR(robot.gripper_width(), 0.0, 1e-4);
}

// A finger thrown out of its 0-0.04 m travel, as a diverging solver would.
TEST_F(RobotMonitorTest, AJointFarBeyondItsLimitIsAFault) {
  const Scene scene = RobotRoom();
  PhysicsWorld world(scene, PhysicsConfig{});
  auto robots = PlaceSceneRobots(world);
  RobotArticulation& robot = *robots.front();
  PhysicsMonitor monitor(world);
  ASSERT_FALSE(Run(world, monitor, 0.5).has_value());
  Eigen::VectorXd q = robot.positions();
  q[*robot.JointIndex("left_finger_joint")] = 0.3;
  robot.ResetPositions(q);
  const auto fault = monitor.Check();
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, PhysicsFault::Kind::kJointBeyondLimit);
  EXPECT_EQ(std::string(fault->kind_name()), "joint_beyond_limit");
  EXPECT_EQ(fault->node, "left_finger");
  EXPECT_NEAR(fault->value, 0.26, 1e-9);
  EXPECT_NE(fault->reason.find("left_finger_joint is at 0.3 m"), std::string::npos)
      << fault->reason;
}

// A finger flung at 100 m/s within its travel (the drive gives it at most 0.1 m/s, and a step
// command about 3 m/s): the same speed limit as a body's, relative to the hand.
TEST_F(RobotMonitorTest, ARobotJointFasterThanTheLimitIsAFault) {
  const Scene scene = RobotRoom();
  PhysicsWorld world(scene, PhysicsConfig{});
  auto robots = PlaceSceneRobots(world);
  PhysicsMonitor monitor(world);
  ASSERT_FALSE(Run(world, monitor, 0.5).has_value());
  btMultiBody& mb = *world.bullet().world().getMultiBody(0);
  const int finger = LinkOfJoint(mb, "left_finger_joint");
  ASSERT_GE(finger, 0);
  mb.setJointVel(finger, 100.0);
  const auto fault = monitor.Check();
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, PhysicsFault::Kind::kTooFast);
  EXPECT_EQ(fault->node, "left_finger");
  EXPECT_NEAR(fault->value, 100.0, 1e-3);
  EXPECT_NE(fault->reason.find("left_finger_joint moves at 100 m/s, above the limit of 50 m/s"),
            std::string::npos)
      << fault->reason;
}

}  // namespace
}  // namespace kitchensim::sim
