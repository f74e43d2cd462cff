#include "sim/robot/robot_articulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "common/random.h"
#include "control/arm/inverse_kinematics.h"
#include "control/arm/kinematic_model.h"
#include "control/arm/resolved_rate_controller.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kRobot = fs::path(KITCHENSIM_SOURCE_DIR) / "assets/robots/kitchen_robot.urdf";
const fs::path kIiwa = fs::path(KITCHENSIM_SHARED_DIR) / "data/robots/kuka_iiwa/model.urdf";

Scene RobotScene(const fs::path& urdf, const std::string& extra_nodes = "") {
  MeshCache meshes;
  return LoadSceneFromString(
      R"(
nodes:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shape: {box: [4, 4, 0.1]}
)" + extra_nodes +
          R"(
robots:
  - name: robot
    urdf: )" +
          urdf.string() +
          (urdf == kRobot
               ? "\n    sensors: " + (urdf.parent_path() / "kitchen_robot_sensors.yaml").string()
               : "") +
          R"(
    pose: {xyz: [0.1, -0.2, 0.0], rpy_deg: [0, 0, 30]}
)",
      (fs::temp_directory_path() / "robot_scene.yaml").string(), meshes);
}

// Bullet's link poses after ResetPositions must equal the control model's forward kinematics:
// two independent implementations of the same URDF (1e-6 m, 1e-6 rad as the issue asks).
void ExpectForwardKinematicsAgree(const fs::path& urdf) {
  const Scene scene = RobotScene(urdf);
  PhysicsWorld world(scene, PhysicsConfig{});
  const auto& placement = scene.robots().front();
  RobotArticulation robot(world, 0, *placement.description, ConfigFromSensors(placement));
  const control::KinematicModel model = control::KinematicModel::FromUrdfFile(urdf);
  // the articulation has every joint; the model's q leaves out mimic joints (they follow)
  ASSERT_GE(robot.num_joints(), model.num_positions());
  RandomStream random(11);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(model.num_positions());
    for (int i = 0; i < q.size(); ++i) {
      const double lo = std::max(model.lower_limits()[i], -3.0);
      const double hi = std::min(model.upper_limits()[i], 3.0);
      q[i] = random.Uniform(lo, hi);
    }
    // the articulation orders joints by URDF document order; the model by its own: map by name
    Eigen::VectorXd q_sim(robot.num_joints());
    for (int i = 0; i < model.num_positions(); ++i) {
      q_sim[*robot.JointIndex(model.position_names()[i])] = q[i];
    }
    robot.ResetPositions(q_sim);
    const auto X_BL = model.ForwardKinematics(q);
    for (std::size_t l = 0; l < model.links().size(); ++l) {
      const auto node = robot.LinkNode(model.links()[l].name);
      ASSERT_TRUE(node) << model.links()[l].name;
      const Eigen::Isometry3d X_WL_model = placement.X_WB * X_BL[l];
      const Eigen::Isometry3d& X_WL_sim = world.world_pose(*node);
      EXPECT_LT((X_WL_model.translation() - X_WL_sim.translation()).norm(), 1e-6)
          << model.links()[l].name << " trial " << trial;
      const Eigen::AngleAxisd err(X_WL_model.linear().transpose() * X_WL_sim.linear());
      EXPECT_LT(std::abs(err.angle()), 1e-6) << model.links()[l].name << " trial " << trial;
    }
  }
}

TEST(RobotArticulationTest, ForwardKinematicsMatchesTheControlModelDefaultRobot) {
  ExpectForwardKinematicsAgree(kRobot);
}

TEST(RobotArticulationTest, ForwardKinematicsMatchesTheControlModelIiwa) {
  ExpectForwardKinematicsAgree(kIiwa);
}

// The default gripper's right finger mimics the left (one drive, as in a real parallel-jaw
// gripper). Two independent finger drives squeezing an object leave it in neutral equilibrium
// between them: held cups drifted sideways at up to 1.7 mm/s.
TEST(RobotArticulationTest, AMimicJointFollowsItsLeaderAndHasNoDriveOfItsOwn) {
  const Scene scene = RobotScene(kRobot);
  PhysicsWorld world(scene, PhysicsConfig{});
  RobotArticulation robot(world, 0, *scene.robots().front().description,
                          ConfigFromSensors(scene.robots().front()));
  const int left = *robot.JointIndex("left_finger_joint");
  const int right = *robot.JointIndex("right_finger_joint");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_joints());
  q[left] = 0.03;
  q[right] = 0.01;  // overridden: the follower takes its leader's position
  robot.ResetPositions(q);
  EXPECT_DOUBLE_EQ(robot.positions()[right], 0.03);
  EXPECT_THROW(robot.CommandJoint(right, 0.0, 0.0, 10.0), std::invalid_argument);

  robot.CommandGripper(0.05, 20.0);
  double worst_m = 0.0;
  for (int i = 0; i < 240; ++i) {
    world.Step();
    worst_m = std::max(worst_m, std::abs(robot.positions()[right] - robot.positions()[left]));
  }
  // the drive closes both fingers from 0.06 to 0.05 m; the coupling keeps them within 0.1 mm
  EXPECT_NEAR(robot.gripper_width(), 0.05, 5e-4);
  EXPECT_LT(worst_m, 1e-4);
}

// The gripper closed on nothing (a grasp that missed) and held closed: the fingers stop at
// their closed limit (0 m, pads touching) and stay there, at no more than the commanded speed.
// Closing as the robot's drive does (the width ramped at the gripper logic's 0.05 m/s), and as a
// step to closed (the drive's whole effort at once), each with the grasp skill's 40 N.
TEST(RobotArticulationTest, AGripperClosedOnNothingStopsAtItsClosedLimit) {
  for (const bool ramp : {true, false}) {
    const Scene scene = RobotScene(kRobot);
    PhysicsWorld world(scene, PhysicsConfig{});
    RobotArticulation robot(world, 0, *scene.robots().front().description,
                            ConfigFromSensors(scene.robots().front()));
    robot.ResetPositions(Eigen::VectorXd::Zero(robot.num_joints()));
    const std::vector<int> fingers = {*robot.JointIndex("left_finger_joint"),
                                      *robot.JointIndex("right_finger_joint")};
    robot.CommandGripper(0.08, 40.0);
    for (int i = 0; i < 240; ++i) world.Step();
    ASSERT_NEAR(robot.gripper_width(), 0.08, 5e-4);

    constexpr double kSpeed = 0.05;  // width [m/s]: each finger at half of it
    double width_m = robot.gripper_width(), beyond_m = 0.0, fastest_mps = 0.0;
    while (world.time() < 4.0) {  // 1.6 s of closing (ramped), then held closed
      width_m = ramp ? std::max(0.0, width_m - kSpeed * world.dt()) : 0.0;
      robot.CommandGripper(width_m, 40.0);
      world.Step();
      for (const int f : fingers) {
        const double q = robot.positions()[f];
        beyond_m = std::max({beyond_m, -q, q - 0.04});
        fastest_mps = std::max(fastest_mps, std::abs(robot.velocities()[f]));
      }
    }
    // Bullet's limit is a velocity-level constraint corrected over a few steps: a finger driven
    // into its stop by its drive sits within a fraction of a millimetre of it (0.54 mm at the
    // open stop is the most seen in 16 case-study episodes)
    EXPECT_LT(beyond_m, 1e-3) << (ramp ? "ramped" : "step");
    EXPECT_NEAR(robot.gripper_width(), 0.0, 1e-4) << (ramp ? "ramped" : "step");
    for (const int f : fingers) EXPECT_LT(std::abs(robot.velocities()[f]), 1e-3);
    // ramped, a finger follows its half of the ramp (0.025 m/s) within the URDF's 0.1 m/s;
    // stepped, the servo asks for position_gain * 0.04 m per step (2.9 m/s at 240 Hz) and the
    // 70 N drive cannot give more
    const double servo_mps = ArticulationConfig{}.position_gain * 0.04 / world.dt();
    EXPECT_LT(fastest_mps, ramp ? 0.1 : 1.05 * servo_mps) << (ramp ? "ramped" : "step");
  }
}

// A robot link striking a resting box: the impact's approach speed is the link's. Bullet keeps a
// link's motion as joint rates, not as a body velocity; read as a body, the link stood still and
// the strike went unheard (below impact_min_speed_mps).
TEST(RobotArticulationTest, ALinkStrikingABodyIsAnImpactAtTheLinksSpeed) {
  const fs::path urdf = fs::temp_directory_path() / "kitchensim_paddle.urdf";
  std::ofstream(urdf) << R"(<?xml version="1.0"?>
<robot name="paddle_robot">
  <link name="base_link"/>
  <joint name="slide" type="prismatic">
    <parent link="base_link"/>
    <child link="paddle"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="200"/>
  </joint>
  <link name="paddle">
    <inertial><mass value="1"/><inertia ixx="3e-4" iyy="3e-4" izz="3e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.04 0.04 0.04"/></geometry></collision>
  </link>
</robot>
)";
  // the box 0.3 m ahead of the paddle along the slide, square to it, in RobotScene's placement
  // of the robot (at (0.1, -0.2) turned 30 degrees)
  const Scene scene = RobotScene(urdf, R"(  - name: box
    pose: {xyz: [0.359808, -0.05, 0.05], rpy_deg: [0, 0, 30]}
    shape: {box: [0.1, 0.1, 0.1]}
    body: {type: dynamic, mass: 0.2, friction: 0.5}
)");
  PhysicsWorld world(scene, PhysicsConfig{});
  RobotArticulation robot(world, 0, *scene.robots().front().description,
                          ConfigFromSensors(scene.robots().front()));
  robot.ResetPositions(Eigen::VectorXd::Zero(1));
  for (int i = 0; i < 24; ++i) world.Step();  // the box settles on the floor, silently
  world.TakeImpacts();
  constexpr double kSpeed = 0.5;
  robot.CommandVelocities(Eigen::VectorXd::Constant(1, kSpeed));
  std::vector<ImpactEvent> strikes;
  for (int i = 0; i < 240 && strikes.empty(); ++i) {
    world.Step();
    for (const ImpactEvent& e : world.TakeImpacts()) {
      const bool paddle = e.node_a.find("paddle") != std::string::npos ||
                          e.node_b.find("paddle") != std::string::npos;
      if (paddle && (e.node_a == "box" || e.node_b == "box")) strikes.push_back(e);
    }
  }
  ASSERT_FALSE(strikes.empty()) << "the paddle's strike on the box was not heard";
  // the 1 kg paddle at its servoed 0.5 m/s against a box at rest: the approach speed is the
  // paddle's (the motor holds it within a few per cent of the target)
  EXPECT_NEAR(strikes.front().normal_speed_mps, kSpeed, 0.05 * kSpeed);
}

// The Cartesian resolved-rate controller closing the loop on Bullet's joint state: the tcp goes
// 0.3 m along a straight line in 2 s (quintic timing, peak 0.28 m/s) over the counter, the
// motors servoing on the integrated command. The issue bounds the deviation at 5 mm.
TEST(RobotArticulationTest, TheCartesianControllerDrivesTheSimulatedTcpAlongALine) {
  const Scene scene = RobotScene(kRobot);
  PhysicsWorld world(scene, PhysicsConfig{});
  const auto& placement = scene.robots().front();
  RobotArticulation robot(world, 0, *placement.description, ConfigFromSensors(placement));
  const control::KinematicModel model = control::KinematicModel::FromUrdfFile(kRobot);
  const int tcp = model.LinkIndex("tcp");
  const int tcp_node = *robot.LinkNode("tcp");
  std::vector<int> to_sim(model.num_positions());
  for (int i = 0; i < model.num_positions(); ++i) {
    to_sim[i] = *robot.JointIndex(model.position_names()[i]);
  }

  // the gripper pointing down, 0.35 m in front of the shoulder, in the robot's base frame B
  Eigen::Isometry3d X_start = Eigen::Isometry3d::Identity();
  X_start.linear() =
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X_start.translation() = Eigen::Vector3d(0.55, -0.33, 1.00);
  const Eigen::Vector3d p_start = X_start.translation();
  const Eigen::Vector3d direction = Eigen::Vector3d(0.3, 1.0, 0.2).normalized();
  const Eigen::Vector3d p_end = p_start + 0.3 * direction;
  const control::IkResult ik =
      control::InverseKinematics(model, 0, tcp).Solve(X_start, model.MidRangePositions());
  ASSERT_TRUE(ik.converged);
  Eigen::VectorXd q_sim = Eigen::VectorXd::Zero(robot.num_joints());
  for (int i = 0; i < model.num_positions(); ++i) q_sim[to_sim[i]] = ik.q[i];
  robot.ResetPositions(q_sim);

  control::ResolvedRateController controller(model, 0, tcp);
  const int steps_per_tick = 2;  // control at 120 Hz under 240 Hz physics
  const double dt = steps_per_tick * world.dt();
  constexpr double kDuration = 2.0;
  Eigen::VectorXd q_cmd = ik.q;
  double max_deviation = 0.0;
  for (int tick = 0; tick * dt <= kDuration + 0.5; ++tick) {
    const double t = tick * dt;
    const double tau = std::min(t / kDuration, 1.0);
    const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
    const double ds = t < kDuration ? 30 * tau * tau * (1 - tau) * (1 - tau) / kDuration : 0.0;
    Eigen::Isometry3d X_BD = X_start;
    X_BD.translation() = p_start + s * (p_end - p_start);
    control::Vector6d V_ff = control::Vector6d::Zero();
    V_ff.tail<3>() = ds * (p_end - p_start);
    Eigen::VectorXd q(model.num_positions());
    for (int i = 0; i < model.num_positions(); ++i) q[i] = robot.positions()[to_sim[i]];
    const Eigen::VectorXd qdot = controller.Step(q, X_BD, V_ff, dt);
    q_cmd += qdot * dt;
    for (const int i : controller.chain().position_indices) {
      robot.CommandJoint(to_sim[i], q_cmd[i], qdot[i], model.effort_limits()[i]);
    }
    for (int k = 0; k < steps_per_tick; ++k) world.Step();

    const Eigen::Vector3d p_BE =
        (placement.X_WB.inverse() * world.world_pose(tcp_node)).translation();
    const Eigen::Vector3d from_start = p_BE - p_start;
    const double along = from_start.dot(direction);
    const double deviation = along < 0.0   ? from_start.norm()
                             : along > 0.3 ? (p_BE - p_end).norm()
                                           : (from_start - along * direction).norm();
    max_deviation = std::max(max_deviation, deviation);
  }
  const Eigen::Vector3d p_BE =
      (placement.X_WB.inverse() * world.world_pose(tcp_node)).translation();
  std::printf("simulated line: max deviation %.3f mm, final error %.3f mm\n", 1e3 * max_deviation,
              1e3 * (p_BE - p_end).norm());
  EXPECT_LT(max_deviation, 0.005);
  EXPECT_LT((p_BE - p_end).norm(), 0.002);
}

TEST(RobotArticulationTest, MotorsHoldAPostureAgainstGravity) {
  const Scene scene = RobotScene(kRobot);
  PhysicsWorld world(scene, PhysicsConfig{});
  RobotArticulation robot(world, 0, *scene.robots().front().description,
                          ConfigFromSensors(scene.robots().front()));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_joints());
  q[*robot.JointIndex("arm_joint2")] = 0.6;
  q[*robot.JointIndex("arm_joint4")] = -1.2;
  robot.ResetPositions(q);
  for (int i = 0; i < 480; ++i) world.Step();
  // position servo with the URDF's effort limits: steady-state error under gravity below 1 mrad
  EXPECT_LT((robot.positions() - q).cwiseAbs().maxCoeff(), 1e-3) << robot.positions().transpose();
}

TEST(RobotArticulationTest, ForceTorqueSensorWeighsTheHand) {
  const Scene scene = RobotScene(kRobot);
  PhysicsWorld world(scene, PhysicsConfig{});
  const auto& description = *scene.robots().front().description;
  RobotArticulation robot(world, 0, description, ConfigFromSensors(scene.robots().front()));
  robot.ResetPositions(Eigen::VectorXd::Zero(robot.num_joints()));
  for (int i = 0; i < 240; ++i) world.Step();
  // hanging free, the tool beyond the sensor weighs m g: hand, fingers, pads
  double m = 0.0;
  for (const auto& l : description.links) {
    if (l.inertial && (l.name == "hand" || l.name.find("finger") != std::string::npos ||
                       l.name.find("pad") != std::string::npos)) {
      m += l.inertial->mass;
    }
  }
  EXPECT_NEAR(robot.ForceTorque().force_S.norm(), m * 9.81, 1e-6 * m * 9.81 + 1e-9);
}

}  // namespace
}  // namespace kitchensim::sim
