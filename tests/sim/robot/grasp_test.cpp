// A scripted physical grasp with the default robot: friction only, no attaching constraint.
// Pick a cup from a counter, lift it 0.2 m, hold it 5 s, place it 0.3 m away. The script uses
// the control model's inverse kinematics and joint trajectories and drives Bullet's motors.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/random.h"
#include "control/arm/inverse_kinematics.h"
#include "control/arm/joint_trajectory.h"
#include "control/arm/kinematic_model.h"
#include "sim/robot/robot_articulation.h"
#include "sim/scene/scene_loader.h"
#include "sim/sensors/tactile_array.h"

namespace kitchensim::sim {
namespace {

namespace fs = std::filesystem;

struct GraspOutcome {
  bool ik_ok = false;
  double lift_m = 0.0;              // how far the cup rose
  double slip_during_hold_m = 0.0;  // cup motion relative to the TCP over the 5 s hold
  double place_error_m = 0.0;       // distance of the placed cup from its target (horizontal)
  double tilt_rad = 0.0;            // the placed cup's tilt from upright
  int iterations_free = 0;          // solver iterations with the hand open above the cup
  int iterations_held = 0;          // ... and while it holds the cup
  // the midpoint of the pads' centres of pressure (their taxel arrays) against the cup's axis,
  // horizontal, while it is held
  double pressure_error_m = 0.0;
  bool pressure_read = false;
};

// The counter top is at z = 0.9; the cup (7 cm across, 9 cm tall, 0.25 kg) stands on it. The
// hand closes `offset_x_m` beside its axis along the pads.
GraspOutcome RunScriptedGrasp(std::uint64_t seed, double offset_x_m = 0.0) {
  RandomStream random(seed);
  const double dx = random.Uniform(-0.03, 0.03), dy = random.Uniform(-0.03, 0.03);
  const Eigen::Vector3d p_cup(0.62 + dx, 0.1 + dy, 0.945);
  const fs::path urdf = fs::path(KITCHENSIM_SOURCE_DIR) / "assets/robots/kitchen_robot.urdf";
  MeshCache meshes;
  const Scene scene =
      LoadSceneFromString(R"(
nodes:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shape: {box: [4, 4, 0.1]}
  - name: counter
    pose: {xyz: [0.85, 0, 0.45]}
    shape: {box: [0.6, 1.6, 0.9]}
    body: {type: static, friction: 0.6}
  - name: cup
    pose: {xyz: [)" + std::to_string(p_cup.x()) +
                              ", " + std::to_string(p_cup.y()) + ", " + std::to_string(p_cup.z()) +
                              R"(]}
    shape: {cylinder: {radius: 0.035, length: 0.09}}
    body: {type: dynamic, mass: 0.25, friction: 0.9, restitution: 0.1, rolling_friction: 0.001}
robots:
  - {name: robot, urdf: )" + urdf.string() +
                              R"(, sensors: )" +
                              (urdf.parent_path() / "kitchen_robot_sensors.yaml").string() +
                              R"(}
)",
                          "grasp_scene.yaml", meshes);
  PhysicsWorld world(scene, PhysicsConfig{});
  RobotArticulation robot(world, 0, *scene.robots().front().description,
                          ConfigFromSensors(scene.robots().front()));
  const control::KinematicModel model = control::KinematicModel::FromUrdfFile(urdf);
  const int base = model.LinkIndex("base_link"), tcp = model.LinkIndex("tcp");
  const int cup = *scene.Find("cup"), tcp_node = *scene.Find("tcp");

  // model order <-> articulation order
  std::vector<int> to_sim(model.num_positions());
  for (int i = 0; i < model.num_positions(); ++i)
    to_sim[i] = *robot.JointIndex(model.position_names()[i]);
  auto sim_q = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd out = robot.positions();
    for (int i = 0; i < model.num_positions(); ++i) out[to_sim[i]] = q[i];
    return out;
  };

  // top-down grasp: the approach axis (tcp z) points down, the fingers close along world y
  Eigen::Matrix3d R_down;
  R_down << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  auto pose = [&](const Eigen::Vector3d& p) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R_down;
    X.translation() = p;
    return X;
  };
  control::IkOptions ik_options;
  ik_options.seed = seed;
  control::InverseKinematics ik(model, base, tcp, ik_options);
  GraspOutcome out;
  Eigen::VectorXd seed_q = model.MidRangePositions();
  std::vector<Eigen::VectorXd> q_at;
  // the tcp 3.5 cm below the cup's rim keeps the palm just clear of it
  const double grasp_z = p_cup.z() + 0.045 - 0.035;
  const Eigen::Vector3d place(p_cup.x(), p_cup.y() - 0.3, grasp_z);
  const double hand_x = p_cup.x() + offset_x_m;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(hand_x, p_cup.y(), grasp_z + 0.15),
                                   Eigen::Vector3d(hand_x, p_cup.y(), grasp_z),
                                   Eigen::Vector3d(p_cup.x(), p_cup.y(), grasp_z + 0.2),
                                   Eigen::Vector3d(place.x(), place.y(), grasp_z + 0.2),
                                   Eigen::Vector3d(place.x(), place.y(), grasp_z + 0.003),
                                   Eigen::Vector3d(place.x(), place.y(), grasp_z + 0.15)}) {
    const control::IkResult r = ik.Solve(pose(p), seed_q);
    if (!r.converged) return out;
    q_at.push_back(r.q);
    seed_q = r.q;
  }
  out.ik_ok = true;

  const Eigen::VectorXd v_max = 0.5 * model.velocity_limits().cwiseMin(1.0);
  const Eigen::VectorXd a_max = 2.0 * v_max;
  robot.ResetPositions(sim_q(q_at[0]));
  robot.CommandGripper(0.08, 40.0);
  auto settle = [&](double seconds) {
    for (int i = 0; i < std::lround(seconds / world.dt()); ++i) world.Step();
  };
  auto move = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    const control::JointTrajectory path({from, to}, v_max, a_max, control::TimeProfile::kQuintic);
    const double start = world.time();
    while (world.time() - start < path.duration() + 0.25) {
      const auto s = path.Sample(world.time() - start + world.dt());
      // the arm's joints follow the path; the fingers keep the gripper's command
      for (const int i : ik.chain().position_indices) {
        robot.CommandJoint(to_sim[i], s.position[i], s.velocity[i], 1e9);
      }
      world.Step();
    }
  };
  settle(0.5);
  out.iterations_free = world.solver_iterations_last_step();
  move(q_at[0], q_at[1]);           // down around the cup
  robot.CommandGripper(0.0, 20.0);  // squeeze with 20 N
  settle(0.8);
  const double z_before = world.world_pose(cup).translation().z();
  move(q_at[1], q_at[2]);  // lift 0.2 m
  out.lift_m = world.world_pose(cup).translation().z() - z_before;
  const Eigen::Isometry3d X_TC_start = world.world_pose(tcp_node).inverse() * world.world_pose(cup);
  settle(5.0);  // hold
  {
    const TactileArraySpec taxels;
    RandomStream noise(seed);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    out.pressure_read = true;
    for (const PadReading& pad : robot.Pads()) {
      const TactileReading r = ReadTactileArray(taxels, pad.contacts, noise);
      out.pressure_read = out.pressure_read && r.centre_P.has_value();
      if (r.centre_P) sum += pad.X_WP * Eigen::Vector3d(r.centre_P->x(), r.centre_P->y(), 0.0);
    }
    const Eigen::Vector3d p_W_cup = world.world_pose(cup).translation();
    out.pressure_error_m = (0.5 * sum - p_W_cup).head<2>().norm();
  }
  out.iterations_held = world.solver_iterations_last_step();
  const Eigen::Isometry3d X_TC_end = world.world_pose(tcp_node).inverse() * world.world_pose(cup);
  out.slip_during_hold_m = (X_TC_end.translation() - X_TC_start.translation()).norm();
  move(q_at[2], q_at[3]);            // carry 0.3 m
  move(q_at[3], q_at[4]);            // lower onto the counter
  robot.CommandGripper(0.08, 40.0);  // let go
  settle(0.6);
  move(q_at[4], q_at[5]);  // retreat
  settle(0.5);
  const Eigen::Isometry3d& X_WCup = world.world_pose(cup);
  out.place_error_m = (X_WCup.translation().head<2>() - place.head<2>()).norm();
  out.tilt_rad = std::acos(std::clamp(X_WCup.linear().col(2).z(), -1.0, 1.0));
  return out;
}

// The issue's criteria: lifted with the hand, at most 5 mm of slip over the 5 s hold, placed
// within 2 cm of the target and standing (tilt under 10 degrees).
bool Succeeded(const GraspOutcome& o) {
  return o.ik_ok && o.lift_m > 0.18 && o.slip_during_hold_m < 0.005 && o.place_error_m < 0.02 &&
         o.tilt_rad < 0.17;
}

#if !KITCHENSIM_ACCEPTANCE
void ExpectSuccess(const GraspOutcome& o, std::uint64_t seed) {
  ASSERT_TRUE(o.ik_ok) << "seed " << seed;
  EXPECT_GT(o.lift_m, 0.18) << "seed " << seed << ": the cup must come up with the hand";
  EXPECT_LT(o.slip_during_hold_m, 0.005) << "seed " << seed;
  EXPECT_LT(o.place_error_m, 0.02) << "seed " << seed;
  EXPECT_LT(o.tilt_rad, 0.17) << "seed " << seed << ": the cup must stand upright";
  EXPECT_TRUE(Succeeded(o)) << "seed " << seed;
}

// Seed 102 let the cup drift 8.6 mm during the hold while the fingers had a drive each (the
// pair was free to translate along the closing axis); with one coupled drive it must not move.
TEST(GraspTest, ScriptedPickHoldAndPlaceWithFrictionOnly) {
  for (const std::uint64_t seed : {1, 2, 3, 102}) {
    const GraspOutcome o = RunScriptedGrasp(seed);
    ExpectSuccess(o, seed);
    // static friction holds the cup: 2 pads x 0.9 x 20 N = 36 N against its 2.5 N weight, so
    // anything above solver noise (well under a millimetre) is creep
    EXPECT_LT(o.slip_during_hold_m, 1e-3) << "seed " << seed;
    // the solver works hard only while the hand holds something
    EXPECT_EQ(o.iterations_free, PhysicsConfig{}.free_solver_iterations) << "seed " << seed;
    EXPECT_EQ(o.iterations_held, PhysicsConfig{}.solver_iterations) << "seed " << seed;
  }
}

// The pads' taxel arrays find a cup the hand closed on 4 mm beside its axis (the error a head
// camera's estimate leaves) to within the accuracy the sensors file states (0.3 mm; measured
// 0.25, 0.03 and 0.32 mm for -4, 0 and 4 mm): the line where the cup's side touches each pad
// is its axis. Horizontal error of the midpoint of the two centres (on the pads' mid-planes,
// whose midpoint is the cup's centre across the pads as well).
TEST(GraspTest, ThePadsFeelWhereTheCupSitsInTheHand) {
  for (const double offset : {-0.004, 0.0, 0.004}) {
    const GraspOutcome o = RunScriptedGrasp(2, offset);
    ASSERT_TRUE(o.ik_ok);
    EXPECT_GT(o.lift_m, 0.18) << "offset " << offset;
    ASSERT_TRUE(o.pressure_read) << "offset " << offset;
    // 2 sigma: single grasps, not a mean
    EXPECT_LT(o.pressure_error_m, 2.0 * TactileArraySpec{}.accuracy_m) << "offset " << offset;
  }
}

#else
// Acceptance (ctest -L acceptance): 20 seeds with the cup moved by up to 3 cm; at least 19 succeed.
TEST(GraspAcceptance, TwentySeeds) {
  int successes = 0;
  for (std::uint64_t seed = 100; seed < 120; ++seed) {
    const GraspOutcome o = RunScriptedGrasp(seed);
    const bool ok = Succeeded(o);
    successes += ok;
    std::printf(
        "seed %llu: lift %.4f m, hold slip %.3f mm, place error %.3f mm, tilt %.4f rad %s\n",
        static_cast<unsigned long long>(seed), o.lift_m, 1e3 * o.slip_during_hold_m,
        1e3 * o.place_error_m, o.tilt_rad, ok ? "ok" : "FAILED");
  }
  std::printf("grasp acceptance: %d of 20 succeeded\n", successes);
  EXPECT_GE(successes, 19);
}
#endif

}  // namespace
}  // namespace kitchensim::sim
