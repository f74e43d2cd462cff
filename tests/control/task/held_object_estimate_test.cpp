#include "control/task/held_object_estimate.h"

#include <gtest/gtest.h>

#include "control/task/task_model.h"

namespace kitchensim::control {
namespace {

// A top-down hand at the grasp: the tcp over the target estimate.
Eigen::Isometry3d HandAt(const Eigen::Vector3d& p_WE) {
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
  X_WE.linear() = TopDownGraspRotation();
  X_WE.translation() = p_WE;
  return X_WE;
}

TEST(HeldObjectEstimateTest, WithoutTouchTheObjectIsWhereTheGraspBelievedIt) {
  const Eigen::Isometry3d X_WE = HandAt({0.7, 0.1, 1.0});
  HeldObjectEstimate held;
  held.Begin(X_WE, Eigen::Vector3d(0.7, 0.1, 0.98), 0.003);
  EXPECT_TRUE(held.holding());
  EXPECT_NEAR(held.p_E().norm(), 0.0, 1e-12);  // at the tcp, the height dropped
  // a put-down at B puts the tcp over B
  EXPECT_TRUE(
      held.TcpFor({0.7, -0.2, 1.1}, X_WE.linear()).isApprox(Eigen::Vector3d(0.7, -0.2, 1.1)));
}

// The head camera's 3 mm against the pads' 0.1 mm: the pads' centre decides, and the tcp goes
// where it puts the object on B.
TEST(HeldObjectEstimateTest, ThePadsFindAnOffsetTheCameraMissedAndThePutDownCorrectsIt) {
  const Eigen::Isometry3d X_WE = HandAt({0.7, 0.1, 1.0});
  HeldObjectEstimate held;
  held.Begin(X_WE, Eigen::Vector3d(0.7, 0.1, 0.98), 0.003);
  const Eigen::Vector3d p_W_object(0.703, 0.0985, 0.99);  // 3 mm in x, -1.5 mm in y off
  for (int i = 0; i < 10; ++i) held.AddPressure(X_WE, p_W_object, 0.0001);
  const Eigen::Vector3d p_W_tcp = held.TcpFor({0.72, -0.22, 1.1}, X_WE.linear());
  // fused: 3 mm * 9 / (9 + 0.01) = 2.997 mm
  EXPECT_NEAR(p_W_tcp.x(), 0.72 - 0.003 * 9.0 / 9.01, 1e-7);
  EXPECT_NEAR(p_W_tcp.y(), -0.22 + 0.0015 * 9.0 / 9.01, 1e-7);
  EXPECT_NEAR(p_W_tcp.z(), 1.1, 1e-12);
}

// The palm camera's 0.2 mm against the pads' 0.2 mm: each counts half.
TEST(HeldObjectEstimateTest, EqualErrorsCountHalfEach) {
  const Eigen::Isometry3d X_WE = HandAt({0.5, 0.0, 1.0});
  HeldObjectEstimate held;
  held.Begin(X_WE, Eigen::Vector3d(0.501, 0.0, 0.98), 0.0002);
  held.AddPressure(X_WE, Eigen::Vector3d(0.503, 0.0, 0.99), 0.0002);
  const Eigen::Vector3d p_W = X_WE * held.p_E();
  EXPECT_NEAR(p_W.x(), 0.502, 1e-9);
  EXPECT_NEAR(p_W.y(), 0.0, 1e-9);
}

TEST(HeldObjectEstimateTest, WithoutAVisionPriorThePadsAloneCountAndAnOpenHandForgets) {
  const Eigen::Isometry3d X_WE = HandAt({0.5, 0.0, 1.0});
  HeldObjectEstimate held;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  held.Begin(X_WE, Eigen::Vector3d::Constant(nan), nan);  // found by touch
  held.AddPressure(X_WE, Eigen::Vector3d(0.496, 0.002, 0.99), 0.0001);
  held.AddPressure(X_WE, Eigen::Vector3d(0.498, 0.002, 0.99), 0.0001);
  const Eigen::Vector3d p_W = X_WE * held.p_E();
  EXPECT_NEAR(p_W.x(), 0.497, 1e-9);  // the readings' mean
  EXPECT_NEAR(p_W.y(), 0.002, 1e-9);
  held.Reset();
  EXPECT_FALSE(held.holding());
  EXPECT_NEAR(held.p_E().norm(), 0.0, 1e-12);
  held.AddPressure(X_WE, Eigen::Vector3d(0.496, 0.002, 0.99), 0.0001);  // no hold: ignored
  EXPECT_NEAR(held.p_E().norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace kitchensim::control
