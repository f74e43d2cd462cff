#include "control/task/target_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kitchensim::control {
namespace {

constexpr int kHead = 0;
constexpr int kPalm = 1;
const TargetFusion kNoDrift{0.0, 4.0, 3};

// Two measurements of a static point are weighted by their inverse variances: the fused mean
// and variance of two Gaussians, exactly.
TEST(TargetEstimateTest, WeighsMeasurementsByTheirInverseVariances) {
  TargetEstimate t;
  const Eigen::Vector3d a(0.720, 0.080, 0.961), b(0.722, 0.079, 0.960);
  const double sa = 0.002, sb = 0.001;
  ASSERT_TRUE(t.Fuse(kHead, a, sa, 0.0, 1.0, kNoDrift));
  ASSERT_TRUE(t.Fuse(kPalm, b, sb, 0.0, 1.1, kNoDrift));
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
  ASSERT_TRUE(t.Fuse(kPalm, truth, 1e-4, 0.0, 4.0, TargetFusion{}));
  for (int i = 1; i <= 6; ++i) {
    ASSERT_TRUE(t.Fuse(kHead, truth + Eigen::Vector3d(-0.003, 0.0, -0.01), 0.0076 / std::sqrt(3.0),
                       0.0, 4.0 + 0.1 * i, TargetFusion{}));
  }
  EXPECT_LT((t.p_W() - truth).norm(), 1e-4);
  EXPECT_GT((t.p_W() - truth).norm(), 1e-6);  // they do count, a little
}

// A camera's calibration error is the same in each of its frames: a hundred frames of one camera
// with 1 mm of random and 3 mm of systematic error leave the estimate's systematic share at
// 3 mm (what they have in common), the random share at 1 mm / sqrt(100). Kept apart, the
// estimate knows it is good to 3 mm, not to 0.3 mm as if all of it averaged away.
TEST(TargetEstimateTest, OneCamerasSystematicErrorDoesNotAverageAway) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  const double random_m = 0.001, systematic_m = 0.003;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(t.Fuse(kHead, p, random_m, systematic_m, 1.0 + 0.1 * i, kNoDrift));
  }
  EXPECT_NEAR(std::sqrt(t.systematic_m2()), systematic_m, 1e-12);
  // the random share: that of the mean of 100 frames
  EXPECT_NEAR(t.variance_m2() - t.systematic_m2(), random_m * random_m / 100.0, 1e-15);
}

// Two cameras' calibration errors are independent: a second camera's measurement, as good as
// the first's, halves the systematic variance (the variance of the mean of two independent
// errors), and the estimate's total variance is then that of two measurements exactly.
TEST(TargetEstimateTest, TwoCamerasSystematicErrorsAreIndependent) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 0.003, 1.0, kNoDrift));
  ASSERT_TRUE(t.Fuse(kPalm, p, 0.001, 0.003, 1.0, kNoDrift));
  EXPECT_NEAR(t.systematic_m2(), 0.5 * 0.003 * 0.003, 1e-18);
  EXPECT_NEAR(t.variance_m2(), 0.5 * (0.001 * 0.001 + 0.003 * 0.003), 1e-18);
}

// The weights count both shares: a head measurement at 0.8 m (0.3 mm spread, but 4 mm of
// calibration error) against the palm camera's near the can (0.2 mm, 0.5 mm): the palm camera's
// weight is (16.09) / (16.09 + 0.29) of the two, within its 0.5 mm of it the fused estimate.
TEST(TargetEstimateTest, ThePreciseCameraIsTheOneWithTheSmallerTotalError) {
  TargetEstimate t;
  const Eigen::Vector3d palm(0.720, 0.080, 0.961), head = palm + Eigen::Vector3d(0.0, 0.004, 0.0);
  ASSERT_TRUE(t.Fuse(kHead, head, 0.0003, 0.004, 1.0, kNoDrift));
  ASSERT_TRUE(t.Fuse(kPalm, palm, 0.0002, 0.0005, 1.1, kNoDrift));
  const double w_head = 1.0 / (0.0003 * 0.0003 + 0.004 * 0.004);
  const double w_palm = 1.0 / (0.0002 * 0.0002 + 0.0005 * 0.0005);
  EXPECT_TRUE(t.p_W().isApprox((w_head * head + w_palm * palm) / (w_head + w_palm), 1e-12));
  EXPECT_LT((t.p_W() - palm).norm(), 0.0005);
}

// The head camera taking over from the palm camera near the can (ranking family seed
// 16122154744453235592, 14.07 s): the palm camera's fix is good to 0.3 mm, the head camera's
// frames spread by 0.3 mm but share a calibration error that puts them 13 mm off (3 mm 1-sigma).
// Its frames together count as one measurement of that error: six of them move the estimate by
// about 1 % of their offset, not by more with each frame as if the estimate's systematic share
// were the head camera's own (it was 8 mm off after three frames).
TEST(TargetEstimateTest, AnotherCamerasFramesShareTheirCalibrationErrorAfterASwitch) {
  TargetEstimate t;
  const Eigen::Vector3d truth(0.72, 0.08, 0.961);
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(t.Fuse(kPalm, truth, 0.0002, 0.0003, 13.0 + 0.1 * i, kNoDrift));
  }
  const double palm_variance_m2 = t.variance_m2();
  const Eigen::Vector3d head = truth + Eigen::Vector3d(-0.008, 0.0045, 0.0085);
  for (int i = 1; i <= 6; ++i) {
    ASSERT_TRUE(t.Fuse(kHead, head, 0.0003, 0.003, 14.0 + 0.1 * i, kNoDrift));
  }
  EXPECT_LT((t.p_W() - truth).norm(), 0.0003);
  EXPECT_LT(t.variance_m2(), palm_variance_m2);
  EXPECT_GT(t.variance_m2(), 0.95 * palm_variance_m2);
}

// A frame is read on every control tick until the next arrives: it counts once.
TEST(TargetEstimateTest, FusesEachCameraFrameOnce) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 0.0, 2.0, kNoDrift));
  const double v = t.variance_m2();
  EXPECT_FALSE(t.Fuse(kHead, p, 0.001, 0.0, 2.0, kNoDrift));
  EXPECT_FALSE(t.Fuse(kHead, p, 0.001, 0.0, 1.9, kNoDrift));
  EXPECT_EQ(t.variance_m2(), v);
  // another camera's frame of the same time is a measurement of its own
  EXPECT_TRUE(t.Fuse(kPalm, p, 0.001, 0.0, 2.0, kNoDrift));
  EXPECT_NEAR(t.variance_m2(), v / 2.0, 1e-18);
}

// A measurement that only a moved object explains (5 cm off an estimate good to 1 mm) replaces
// the estimate; one within the gate is fused.
TEST(TargetEstimateTest, RestartsWhenTheObjectMoved) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 0.0, 1.0, kNoDrift));
  const Eigen::Vector3d moved = p + Eigen::Vector3d(0.05, 0.0, 0.0);
  ASSERT_TRUE(t.Fuse(kHead, moved, 0.001, 0.0, 1.1, kNoDrift));
  EXPECT_EQ(t.p_W(), moved);
  EXPECT_NEAR(t.variance_m2(), 1e-6, 1e-18);
  // 3 mm off with both spreads at 1 mm: within 4 sigma of sqrt(3 * 2) mm
  ASSERT_TRUE(t.Fuse(kHead, moved + Eigen::Vector3d(0.003, 0.0, 0.0), 0.001, 0.0, 1.2, kNoDrift));
  EXPECT_NEAR(t.p_W().x(), moved.x() + 0.0015, 1e-12);
}

// A wild measurement of a coarser camera (the palm camera's first sight of the can from 0.5 m,
// 7 cm off with a 4.7 mm spread, seed 9195578603513233457 of the policy ranking) does not
// replace a 0.16 mm estimate; three in a row do: then the object moved.
TEST(TargetEstimateTest, AWildCoarseMeasurementIsIgnoredThreeInARowRestart) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.72, 0.08, 0.961);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.00016, 0.0, 2.7, kNoDrift));
  const Eigen::Vector3d wild = p + Eigen::Vector3d(-0.07, 0.015, 0.0);
  EXPECT_FALSE(t.Fuse(kPalm, wild, 0.0047, 0.0, 2.867, kNoDrift));
  EXPECT_EQ(t.p_W(), p);
  // a consistent measurement in between clears the count
  ASSERT_TRUE(t.Fuse(kHead, p, 0.00016, 0.0, 3.0, kNoDrift));
  EXPECT_FALSE(t.Fuse(kPalm, wild, 0.0047, 0.0, 3.067, kNoDrift));
  EXPECT_FALSE(t.Fuse(kPalm, wild, 0.0047, 0.0, 3.133, kNoDrift));
  EXPECT_LT((t.p_W() - p).norm(), 1e-9);
  ASSERT_TRUE(t.Fuse(kPalm, wild, 0.0047, 0.0, 3.2, kNoDrift));
  EXPECT_EQ(t.p_W(), wild);
}

// The object may creep: an old estimate's variance grows by (drift * dt)^2, so that a new
// measurement weighs more the older the estimate is.
TEST(TargetEstimateTest, VarianceGrowsWithTheDrift) {
  TargetEstimate t;
  const Eigen::Vector3d p(0.7, 0.1, 0.96);
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 0.0, 0.0, TargetFusion{0.001, 4.0, 3}));
  ASSERT_TRUE(t.Fuse(kHead, p, 0.001, 0.0, 1.0, TargetFusion{0.001, 4.0, 3}));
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
  ASSERT_TRUE(t.Fuse(kHead, p, 0.002, 0.0, 1.0, kNoDrift));
  EXPECT_EQ(t.p_W(), p);
  EXPECT_NEAR(t.variance_m2(), 4e-6, 1e-18);
  // unusable measurements are not fused
  EXPECT_FALSE(
      t.Fuse(kHead, Eigen::Vector3d::Constant(TargetEstimate::kNaN), 0.001, 0.0, 2.0, kNoDrift));
  EXPECT_FALSE(t.Fuse(kHead, p, std::nan(""), 0.0, 3.0, kNoDrift));
  EXPECT_FALSE(t.Fuse(-1, p, 0.001, 0.0, 4.0, kNoDrift));
}

// Touch's correction (a finger that landed on the object) moves the estimate and stays while
// the same camera goes on measuring with its bias; the object moving (a restart) or a reset
// ends it.
TEST(TargetEstimateTest, ATouchShiftOutlastsTheCamerasFramesUntilTheTargetRestarts) {
  TargetEstimate t;
  const Eigen::Vector3d seen(0.720, 0.089, 0.961);
  ASSERT_TRUE(t.Fuse(kHead, seen, 0.001, 0.003, 1.0, kNoDrift));
  t.Shift(Eigen::Vector3d(0.0, -0.003, 0.0));
  EXPECT_NEAR(t.p_W().y(), 0.086, 1e-12);
  for (int i = 1; i <= 10; ++i)
    ASSERT_TRUE(t.Fuse(kHead, seen, 0.001, 0.003, 1.0 + 0.1 * i, kNoDrift));
  EXPECT_NEAR(t.p_W().y(), 0.086, 1e-9);
  // the object moved 5 cm: three measurements there restart the estimate, without the shift
  const Eigen::Vector3d moved = seen + Eigen::Vector3d(0.05, 0.0, 0.0);
  for (int i = 1; i <= 3; ++i) t.Fuse(kHead, moved, 0.001, 0.003, 3.0 + 0.1 * i, kNoDrift);
  EXPECT_NEAR((t.p_W() - moved).norm(), 0.0, 1e-9);
  t.Shift(Eigen::Vector3d(0.0, -0.003, 0.0));
  t.Reset(seen);
  EXPECT_NEAR((t.p_W() - seen).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace kitchensim::control
