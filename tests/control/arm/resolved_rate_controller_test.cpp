#include "control/arm/resolved_rate_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/arm/inverse_kinematics.h"

namespace kitchensim::control {
namespace {

const std::string kDefaultRobot =
    std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/kitchen_robot.urdf";
constexpr double kDt = 0.01;  // 100 Hz, the control rate of DESIGN.md

// The gripper pointing straight down at p_BE: the approach axis (hand z) along -z of the base.
Eigen::Isometry3d DownwardPose(const Eigen::Vector3d& p_BE) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X.translation() = p_BE;
  return X;
}

class ResolvedRateTest : public ::testing::Test {
 protected:
  ResolvedRateTest()
      : model_(KinematicModel::FromUrdfFile(kDefaultRobot)), tcp_(model_.LinkIndex("tcp")) {}

  // A configuration with the tcp at X_BE, by inverse kinematics from the mid-range.
  Eigen::VectorXd Configuration(const Eigen::Isometry3d& X_BE) const {
    const IkResult result =
        InverseKinematics(model_, 0, tcp_).Solve(X_BE, model_.MidRangePositions());
    EXPECT_TRUE(result.converged);
    return result.q;
  }

  KinematicModel model_;
  int tcp_;
};

// Drive the tcp 0.3 m along a straight line over the counter (at counter height plus a cup) with
// a quintic timing law, integrating the commanded joint velocities at 100 Hz as ideal velocity
// servos would. The issue bounds the deviation from the line at 5 mm.
TEST_F(ResolvedRateTest, DrivesTheTcpAlongAStraightLine) {
  // 0.35 m in front of the shoulder (0.20, -0.18) and 0.15 m to its right
  const Eigen::Vector3d p_start(0.55, -0.33, 1.00);
  const Eigen::Vector3d p_end = p_start + 0.3 * Eigen::Vector3d(0.3, 1.0, 0.2).normalized();
  const Eigen::Isometry3d X_start = DownwardPose(p_start);
  Eigen::VectorXd q = Configuration(X_start);
  ResolvedRateController controller(model_, 0, tcp_);

  constexpr double kDuration = 2.0;  // s: peak speed 15/8 * 0.3 / 2 = 0.28 m/s
  const Eigen::Vector3d direction = (p_end - p_start).normalized();
  double max_deviation = 0.0;
  double max_lag = 0.0;
  Eigen::VectorXd previous_qdot = Eigen::VectorXd::Zero(model_.num_positions());
  for (int tick = 0; tick <= 300; ++tick) {
    const double t = tick * kDt;
    const double tau = std::min(t / kDuration, 1.0);
    const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
    const double ds = t < kDuration ? 30 * tau * tau * (1 - tau) * (1 - tau) / kDuration : 0.0;
    Eigen::Isometry3d X_BD = X_start;
    X_BD.translation() = p_start + s * (p_end - p_start);
    Vector6d V_ff = Vector6d::Zero();
    V_ff.tail<3>() = ds * (p_end - p_start);

    const Eigen::VectorXd qdot = controller.Step(q, X_BD, V_ff, kDt);
    ASSERT_TRUE(qdot.allFinite());
    EXPECT_TRUE((qdot.cwiseAbs().array() <= model_.velocity_limits().array() + 1e-12).all());
    EXPECT_TRUE(((qdot - previous_qdot).cwiseAbs().array() <=
                 5.0 * model_.velocity_limits().array() * kDt + 1e-12)
                    .all());
    previous_qdot = qdot;
    q += qdot * kDt;
    ASSERT_TRUE(model_.IsWithinLimits(q, 1e-12));

    const Eigen::Vector3d p_BE = model_.FramePose(q, tcp_).translation();
    const Eigen::Vector3d from_start = p_BE - p_start;
    const double along = from_start.dot(direction);
    const double off_line = (from_start - along * direction).norm();
    // beyond the segment's ends the distance to the nearest end counts
    const double deviation = along < 0.0   ? from_start.norm()
                             : along > 0.3 ? (p_BE - p_end).norm()
                                           : off_line;
    max_deviation = std::max(max_deviation, deviation);
    max_lag = std::max(max_lag, (p_BE - X_BD.translation()).norm());
  }
  const Eigen::Isometry3d X_BE = model_.FramePose(q, tcp_);
  std::cout << "line: max deviation " << max_deviation * 1e3 << " mm, max lag " << max_lag * 1e3
            << " mm, final error " << (X_BE.translation() - p_end).norm() * 1e3 << " mm\n";
  EXPECT_LT(max_deviation, 0.005);
  EXPECT_LT((X_BE.translation() - p_end).norm(), 0.001);
  // the hand kept pointing down
  EXPECT_LT(Eigen::AngleAxisd(X_BE.linear() * X_start.linear().transpose()).angle(), 0.01);
}

// An unreachable target 1.3 m from the shoulder (the arm reaches 0.95 m) pulls the arm into the
// stretched-out singularity. The variable damping must keep joint speeds within their limits and
// finite, and the arm must still get as close as it can.
TEST_F(ResolvedRateTest, StaysBoundedAtTheStretchedOutSingularity) {
  const Eigen::Vector3d p_shoulder(0.20, -0.18, 1.14);
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 0.3, -0.2).normalized();
  Eigen::Isometry3d X_BD = Eigen::Isometry3d::Identity();
  // the tool along the stretched arm: hand z along the direction
  X_BD.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), direction).toRotationMatrix();
  X_BD.translation() = p_shoulder + 1.3 * direction;
  Eigen::VectorXd q = Configuration(DownwardPose(Eigen::Vector3d(0.65, 0.0, 1.0)));
  ResolvedRateController controller(model_, 0, tcp_);
  double max_damping = 0.0;
  for (int tick = 0; tick < 600; ++tick) {
    const Eigen::VectorXd qdot = controller.Step(q, X_BD, Vector6d::Zero(), kDt);
    ASSERT_TRUE(qdot.allFinite());
    ASSERT_TRUE((qdot.cwiseAbs().array() <= model_.velocity_limits().array() + 1e-12).all());
    max_damping = std::max(max_damping, controller.last_damping());
    q += qdot * kDt;
  }
  const Eigen::Vector3d p_BE = model_.FramePose(q, tcp_).translation();
  EXPECT_GT(max_damping, 0.0);  // the singular region was entered
  // within 1 cm of full stretch (0.95 m) in the target's direction
  EXPECT_GT((p_BE - p_shoulder).dot(direction), 0.94);
}

TEST_F(ResolvedRateTest, ReachesASetPointAndStops) {
  const Eigen::Isometry3d X_start = DownwardPose(Eigen::Vector3d(0.6, 0.1, 1.05));
  Eigen::VectorXd q = Configuration(X_start);
  Eigen::Isometry3d X_BD = X_start;
  X_BD.translation() += Eigen::Vector3d(-0.1, 0.05, 0.1);
  X_BD.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  ResolvedRateController controller(model_, 0, tcp_);
  Eigen::VectorXd qdot;
  for (int tick = 0; tick < 400; ++tick) {
    qdot = controller.Step(q, X_BD, Vector6d::Zero(), kDt);
    q += qdot * kDt;
  }
  const Vector6d error = PoseError(model_.FramePose(q, tcp_), X_BD);
  EXPECT_LT(error.tail<3>().norm(), 1e-4);
  EXPECT_LT(error.head<3>().norm(), 1e-3);
  // only the posture term may still move the redundant joint, and it is slow by then
  EXPECT_LT(qdot.norm(), 0.05);
}

}  // namespace
}  // namespace kitchensim::control
