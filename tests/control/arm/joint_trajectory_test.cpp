#include "control/arm/joint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kitchensim::control {
namespace {

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

// Single joint, D = 1 rad, v = 1 rad/s, a = 2 rad/s^2: ramps of v/a = 0.5 s cover 0.25 rad each,
// the cruise 0.5 rad in 0.5 s: 1.5 s in all.
TEST(JointTrajectoryTest, TrapezoidTakesTheMinimumTime) {
  const JointTrajectory trajectory({Vec({0.0}), Vec({1.0})}, Vec({1.0}), Vec({2.0}));
  EXPECT_NEAR(trajectory.duration(), 1.5, 1e-12);
  EXPECT_NEAR(trajectory.Sample(0.75).position[0], 0.5, 1e-12);
  EXPECT_NEAR(trajectory.Sample(0.75).velocity[0], 1.0, 1e-12);
  EXPECT_NEAR(trajectory.Sample(0.25).acceleration[0], 2.0, 1e-12);
}

// D = 0.1 rad never reaches 1 rad/s at 2 rad/s^2: a triangle of 2 sqrt(D / a) = 0.447 s.
TEST(JointTrajectoryTest, ShortMoveIsATriangle) {
  const JointTrajectory trajectory({Vec({0.0}), Vec({0.1})}, Vec({1.0}), Vec({2.0}));
  EXPECT_NEAR(trajectory.duration(), 2.0 * std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(trajectory.Sample(trajectory.duration() / 2).velocity[0], std::sqrt(0.2), 1e-12);
}

// Quintic: peak velocity 15/8 D/T and acceleration 5.77 D/T^2; with v = 1, a = 2 the velocity
// bound wins: T = 1.875 s.
TEST(JointTrajectoryTest, QuinticRespectsItsPeaks) {
  const JointTrajectory trajectory({Vec({0.0}), Vec({1.0})}, Vec({1.0}), Vec({2.0}),
                                   TimeProfile::kQuintic);
  EXPECT_NEAR(trajectory.duration(), 1.875, 1e-12);
  EXPECT_NEAR(trajectory.Sample(trajectory.duration() / 2).velocity[0], 1.0, 1e-12);
}

void ExpectWithinLimitsAndConsistent(const JointTrajectory& trajectory, const Eigen::VectorXd& v,
                                     const Eigen::VectorXd& a) {
  constexpr double kDt = 1e-4;
  for (double t = 0.0; t <= trajectory.duration(); t += 0.01) {
    const JointSample sample = trajectory.Sample(t);
    EXPECT_TRUE((sample.velocity.cwiseAbs().array() <= v.array() + 1e-9).all()) << t;
    EXPECT_TRUE((sample.acceleration.cwiseAbs().array() <= a.array() + 1e-9).all()) << t;
    // velocity is the derivative of position (central difference, error ~ kDt^2 |q'''|, or a
    // kink's kDt * a where the trapezoid's acceleration jumps)
    const Eigen::VectorXd fd =
        (trajectory.Sample(t + kDt).position - trajectory.Sample(t - kDt).position) / (2 * kDt);
    EXPECT_LT((fd - sample.velocity).cwiseAbs().maxCoeff(), 1e-3) << t;
  }
}

TEST(JointTrajectoryTest, AllJointsStartAndStopTogetherWithinTheirLimits) {
  const Eigen::VectorXd v = Vec({1.7, 1.7, 2.3});
  const Eigen::VectorXd a = Vec({4.0, 8.0, 3.0});
  const std::vector<Eigen::VectorXd> waypoints = {Vec({0.0, 0.0, 0.0}), Vec({1.2, -0.4, 2.0}),
                                                  Vec({0.2, 0.1, 1.9})};
  for (TimeProfile profile : {TimeProfile::kTrapezoidal, TimeProfile::kQuintic}) {
    const JointTrajectory trajectory(waypoints, v, a, profile);
    ExpectWithinLimitsAndConsistent(trajectory, v, a);
    EXPECT_EQ(trajectory.Sample(-1.0).position, waypoints[0]);
    EXPECT_TRUE(trajectory.Sample(trajectory.duration() + 1.0).position.isApprox(waypoints[2]));
    // the path is the straight line between waypoints: joint 0 and 2 stay proportional
    const JointSample mid = trajectory.Sample(0.3);
    EXPECT_NEAR(mid.position[0] / mid.position[2], 1.2 / 2.0, 1e-9);
  }
  // a tight joint sets the pace: joint 2 (2.0 rad at 3 rad/s^2, 2.3 rad/s) alone needs
  // 2.0 / 2.3 + 2.3 / 3 = 1.636 s for the first segment
  const JointTrajectory single({waypoints[0], waypoints[1]}, v, a);
  EXPECT_NEAR(single.duration(), 2.0 / 2.3 + 2.3 / 3.0, 1e-12);
}

TEST(JointTrajectoryTest, RejectsBadInput) {
  EXPECT_THROW(JointTrajectory({}, Vec({1.0}), Vec({1.0})), std::invalid_argument);
  EXPECT_THROW(JointTrajectory({Vec({0.0}), Vec({1.0})}, Vec({0.0}), Vec({1.0})),
               std::invalid_argument);
  EXPECT_THROW(JointTrajectory({Vec({0.0}), Vec({1.0, 2.0})}, Vec({1.0}), Vec({1.0})),
               std::invalid_argument);
}

}  // namespace
}  // namespace kitchensim::control
