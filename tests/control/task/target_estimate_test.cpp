#include "control/task/target_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kitchensim::control {
namespace {

constexpr int kHead = 0;
constexpr int kPalm = 1;
const TargetFusion kNoDrift{0.0, 4.0};

// Two measurements of a static point are weighted by their inverse variances: the fused mean
// and variance of two Gaussians, exactly.
TEST(TargetEstimateTest, WeighsMeasurementsByTheirInverseVariances) {
  TargetEstimate t;
  const Eigen::Vector3d a(0.720, 0.080, 0.961), b(0.722, 0.079, 0.960);
  const double sa = 0.002, sb = 0.001;
  ASSERT_TRUE(t.Fuse(kHead, a, sa, 1.0, kNoDrift));
  ASSERT_TRUE(t.Fuse(kPalm, b, sb, 1.1, kNoDrift));
  const double wa = 1.0 / (sa * sa), wb = 1.0 / (sb * sb);
  EXPECT_TRUE(t.p_W().isApprox((wa * a + wb * b) / (wa + wb), 1e-12));
  EXPECT_NEAR(t.variance_m2(), 1.0 / (wa + wb), 1e-18);
}

// The case the fusion is for: the palm camera's fix near the can (0.1 mm) survives the switch
// back to the head camera, whose estimates are off by 3 mm (x) and 1 cm (z) with the hand in its
// view but spread by 7.6 mm (scenario 01's last 0.6 s before the grasp): six of them move the
// estimate by 0.05 mm, where taking the newest would be 10 mm off.
TEST(TargetEstimateTest, APreciseFixOutlastsCoarseBiasedMeasurements) {
  TargetEstimate t;
  const Eigen::Vector3d truth(0.72, 0.08, 0.961);
  ASSERT_TRUE(t.Fuse(kPalm, truth, 1e-4, 4.0, TargetFusion{}));
  for (int i = 1; i <= 6; ++i) {
    ASSERT_TRUE(t.Fuse(kHead, truth + Eigen::Vector3d(-0.003, 0.0, -0.01), 0.0076 / std::sqrt(3.0),
                       4.0 + 0.1 * i, TargetFusion{}));
  }
  EXPECT_LT((t.p_W() - truth).norm(), 1e-4);
  EXPECT_GT((t.p_W() - truth).norm(), 1e-6);  // they do count, a little
}

// A frame is read on every control tick until the next arrives: it counts once.
TEST(TargetEstimateTest, FusesEachCameraFrameOnce) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 2.0, kNoDrift));
  const double v = t.variance_m2();
  EXPECT_FALSE(t.Fuse(kHead, p, 0.001, 2.0, kNoDrift));
  EXPECT_FALSE(t.Fuse(kHead, p, 0.001, 1.9, kNoDrift));
  EXPECT_EQ(t.variance_m2(), v);
  // another camera's frame of the same time is a measurement of its own
  EXPECT_TRUE(t.Fuse(kPalm, p, 0.001, 2.0, kNoDrift));
  EXPECT_NEAR(t.variance_m2(), v / 2.0, 1e-18);
}

// A measurement that only a moved object explains (5 cm off an estimate good to 1 mm) replaces
// the estimate; one within the gate is fused.
TEST(TargetEstimateTest, RestartsWhenTheObjectMoved) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 1.0, kNoDrift));
  const Eigen::Vector3d moved = p + Eigen::Vector3d(0.05, 0.0, 0.0);
  ASSERT_TRUE(t.Fuse(kHead, moved, 0.001, 1.1, kNoDrift));
  EXPECT_EQ(t.p_W(), moved);
  EXPECT_NEAR(t.variance_m2(), 1e-6, 1e-18);
  // 3 mm off with both spreads at 1 mm: within 4 sigma of sqrt(3 * 2) mm
  ASSERT_TRUE(t.Fuse(kHead, moved + Eigen::Vector3d(0.003, 0.0, 0.0), 0.001, 1.2, kNoDrift));
  EXPECT_NEAR(t.p_W().x(), moved.x() + 0.0015, 1e-12);
}

// The object may creep: an old estimate's variance grows by (drift * dt)^2, so that a new
// measurement weighs more the older the estimate is.
TEST(TargetEstimateTest, VarianceGrowsWithTheDrift) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 0.0, TargetFusion{0.001, 4.0}));
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 1.0, TargetFusion{0.001, 4.0}));
  // (1e-6 + 1e-6) and 1e-6 fused
  EXPECT_NEAR(t.variance_m2(), 1.0 / (1.0 / 2e-6 + 1.0 / 1e-6), 1e-18);
}

// A prior (a touch, a new object) is replaced by the first measurement; an unknown one too.
TEST(TargetEstimateTest, APriorGivesWayToTheFirstMeasurement) {
  TargetEstimate t;
  EXPECT_FALSE(t.p_W().allFinite());
  t.Reset(Eigen::Vector3d(0.5, 0.0, 0.95));
  EXPECT_TRUE(std::isinf(t.variance_m2()));
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.002, 1.0, kNoDrift));
  EXPECT_EQ(t.p_W(), p);
  EXPECT_NEAR(t.variance_m2(), 4e-6, 1e-18);
  // unusable measurements are not fused
  EXPECT_FALSE(
      t.Fuse(kHead, Eigen::Vector3d::Constant(TargetEstimate::kNaN), 0.001, 2.0, kNoDrift));
  EXPECT_FALSE(t.Fuse(kHead, p, std::nan(""), 3.0, kNoDrift));
  EXPECT_FALSE(t.Fuse(-1, p, 0.001, 4.0, kNoDrift));
}

}  // namespace
}  // namespace kitchensim::control
