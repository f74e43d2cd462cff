#include "control/arm/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <iostream>

#include "common/random.h"

namespace kitchensim::control {
namespace {

const std::string kDefaultRobot =
    std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/kitchen_robot.urdf";
const std::string kIiwa = std::string(KITCHENSIM_SHARED_DIR) + "/data/robots/kuka_iiwa/model.urdf";

// 100 targets made by forward kinematics of random in-limit configurations are reachable by
// construction; the solver starts from the joints' mid-range, not from the answer. 1 mm and
// 0.01 rad are the acceptance bounds; the solver's own tolerances are 100 times tighter.
void ExpectReachesRandomPoses(const std::string& urdf, const std::string& tip, std::uint64_t seed) {
  const KinematicModel model = KinematicModel::FromUrdfFile(urdf);
  const int base = 0;
  const int tip_link = model.LinkIndex(tip);
  const InverseKinematics ik(model, base, tip_link);
  RandomStream random(seed);
  int converged = 0;
  int attempts = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q_true = model.MidRangePositions();
    for (int i : ik.chain().position_indices) {
      q_true[i] = random.Uniform(model.lower_limits()[i], model.upper_limits()[i]);
    }
    const Eigen::Isometry3d X_BD = model.FramePose(q_true, tip_link);
    const IkResult result = ik.Solve(X_BD, model.MidRangePositions());
    attempts += result.attempts;
    // judge by an independent forward kinematics of the answer, not the solver's own numbers
    const Eigen::Isometry3d X_BE = model.FramePose(result.q, tip_link);
    const double position_error = (X_BE.translation() - X_BD.translation()).norm();
    const double orientation_error =
        Eigen::AngleAxisd(X_BD.linear() * X_BE.linear().transpose()).angle();
    EXPECT_TRUE(result.converged) << "trial " << trial;
    EXPECT_LT(position_error, 1e-3) << "trial " << trial;
    EXPECT_LT(orientation_error, 0.01) << "trial " << trial;
    EXPECT_TRUE(model.IsWithinLimits(result.q)) << "trial " << trial;
    EXPECT_NEAR(result.position_error, position_error, 1e-12);
    converged += result.converged ? 1 : 0;
  }
  EXPECT_EQ(converged, 100);
  std::cout << urdf << ": " << converged << "/100 converged, " << attempts / 100.0
            << " attempts per pose\n";
}

TEST(InverseKinematicsTest, DefaultRobotReaches100RandomTcpPoses) {
  ExpectReachesRandomPoses(kDefaultRobot, "tcp", 41);
}

TEST(InverseKinematicsTest, IiwaReaches100RandomFlangePoses) {
  ExpectReachesRandomPoses(kIiwa, "lbr_iiwa_link_7", 42);
}

TEST(InverseKinematicsTest, OnlyTheChainMovesAndOtherJointsKeepTheSeed) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kDefaultRobot);
  const int tcp = model.LinkIndex("tcp");
  const InverseKinematics ik(model, 0, tcp);
  Eigen::VectorXd seed = model.MidRangePositions();
  seed[8] = 0.3;   // head pan
  seed[7] = 0.02;  // gripper
  Eigen::VectorXd q_true = seed;
  q_true.head<7>() << 0.3, 0.6, -0.2, -1.2, 0.4, 0.9, 0.1;
  const IkResult result = ik.Solve(model.FramePose(q_true, tcp), seed);
  ASSERT_TRUE(result.converged);
  EXPECT_EQ(result.q.tail<3>(), seed.tail<3>());
}

TEST(InverseKinematicsTest, UnreachablePoseIsReportedNotConverged) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kIiwa);
  IkOptions options;
  options.max_attempts = 3;
  const InverseKinematics ik(model, 0, model.LinkIndex("lbr_iiwa_link_7"), options);
  Eigen::Isometry3d X_BD = Eigen::Isometry3d::Identity();
  X_BD.translation() = Eigen::Vector3d(2.0, 0.0, 0.5);  // the iiwa reaches about 1.3 m
  const IkResult result = ik.Solve(X_BD, Eigen::VectorXd::Zero(7));
  EXPECT_FALSE(result.converged);
  EXPECT_GT(result.position_error, 0.5);
  EXPECT_TRUE(model.IsWithinLimits(result.q));
  EXPECT_EQ(result.attempts, 3);
}

// SolveEach() shares the restarts between seeds; its results must be Solve()'s, bit for bit, for
// seeds that converge on their own and for seeds that need the restarts.
TEST(InverseKinematicsTest, SolveEachEqualsSolveForEverySeed) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kDefaultRobot);
  const int tcp = model.LinkIndex("tcp");
  IkOptions options;
  options.seed = 7;
  const InverseKinematics ik(model, 0, tcp, options);
  RandomStream random(11);
  Eigen::VectorXd q_true = model.MidRangePositions();
  q_true.head<7>() << 0.3, 0.6, -0.2, -1.2, 0.4, 0.9, 0.1;
  const Eigen::Isometry3d X_AD = model.FramePose(q_true, tcp);
  std::vector<Eigen::VectorXd> seeds;
  for (int k = 0; k < 40; ++k) {
    Eigen::VectorXd q(model.num_positions());
    for (int i = 0; i < q.size(); ++i) {
      q[i] = random.Uniform(model.lower_limits()[i], model.upper_limits()[i]);
    }
    seeds.push_back(q);
  }
  const std::vector<IkResult> each = ik.SolveEach(X_AD, seeds);
  ASSERT_EQ(each.size(), seeds.size());
  int restarted = 0;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const IkResult one = ik.Solve(X_AD, seeds[k]);
    EXPECT_EQ(each[k].converged, one.converged);
    EXPECT_EQ(each[k].attempts, one.attempts);
    EXPECT_EQ(each[k].iterations, one.iterations);
    EXPECT_EQ(each[k].position_error, one.position_error);
    EXPECT_EQ(each[k].orientation_error, one.orientation_error);
    ASSERT_EQ(each[k].q.size(), one.q.size());
    for (int i = 0; i < one.q.size(); ++i) EXPECT_EQ(each[k].q[i], one.q[i]) << k << " " << i;
    if (one.attempts > 1) ++restarted;
  }
  EXPECT_GT(restarted, 0);  // the case the sharing is for occurred
}

}  // namespace
}  // namespace kitchensim::control
