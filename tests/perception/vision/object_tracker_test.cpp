#include "perception/vision/object_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/random.h"

namespace kitchensim::perception {
namespace {

constexpr double kSigma = 0.01;  // measurement noise [m], about the stereo sigma_z at 1.2 m
const Eigen::Matrix3d kCovariance = kSigma * kSigma * Eigen::Matrix3d::Identity();

TEST(ObjectTrackerTest, NoEstimateBeforeTheFirstMeasurement) {
  const ObjectTracker tracker;
  EXPECT_FALSE(tracker.Estimate(1.0).valid);
}

TEST(ObjectTrackerTest, SmoothingReducesTheNoiseOfAStaticObject) {
  ObjectTracker tracker;
  RandomStream rng(1);
  const Eigen::Vector3d truth(0.1, -0.05, 0.9);
  double sum_raw = 0.0, sum_smoothed = 0.0, sum_predicted = 0.0;
  int count = 0;
  for (int k = 0; k < 150; ++k) {
    const double t = k / 15.0;
    const Eigen::Vector3d z = truth + Eigen::Vector3d(rng.Normal(0, kSigma), rng.Normal(0, kSigma),
                                                      rng.Normal(0, kSigma));
    ASSERT_TRUE(tracker.AddMeasurement(t, z, kCovariance));
    if (k >= 30) {  // after the filter has settled
      sum_raw += (z - truth).squaredNorm();
      sum_smoothed += (tracker.Estimate(t).p - truth).squaredNorm();
      sum_predicted += tracker.Estimate(t).covariance_p.trace();
      ++count;
    }
  }
  const double raw_rms = std::sqrt(sum_raw / count);
  const double smoothed_rms = std::sqrt(sum_smoothed / count);
  const double predicted_rms = std::sqrt(sum_predicted / count);
  // with 0.5 m/s^2 process noise at 15 Hz the tracking index sigma_a dt^2 / sigma is 0.22, for
  // which the steady-state position error is about 0.7 of the raw error
  EXPECT_LT(smoothed_rms, 0.8 * raw_rms);
  // and the filter knows its own error: realised within 25% of its covariance
  EXPECT_NEAR(smoothed_rms / predicted_rms, 1.0, 0.25);
}

TEST(ObjectTrackerTest, FollowsAConstantVelocityAndPredictsAcrossMissingFrames) {
  ObjectTrackerOptions options;
  options.acceleration_sigma = 0.05;  // a steadily sliding object
  ObjectTracker tracker(options);
  RandomStream rng(2);
  const Eigen::Vector3d p0(0.0, 0.0, 1.0), v(0.1, 0.0, -0.05);
  for (int k = 0; k < 45; ++k) {
    const double t = k / 15.0;
    const Eigen::Vector3d z =
        p0 + v * t +
        Eigen::Vector3d(rng.Normal(0, kSigma), rng.Normal(0, kSigma), rng.Normal(0, kSigma));
    tracker.AddMeasurement(t, z, kCovariance);
  }
  const TrackedPosition at_last = tracker.Estimate(44 / 15.0);
  EXPECT_LT((at_last.v - v).norm(), 0.03);
  // half a second with no measurement (occlusion): the prediction moves on and is less certain
  const double t_gap = 44 / 15.0 + 0.5;
  const TrackedPosition predicted = tracker.Estimate(t_gap);
  EXPECT_LT((predicted.p - (p0 + v * t_gap)).norm(), 0.03);
  EXPECT_GT(predicted.covariance_p.trace(), at_last.covariance_p.trace());
  EXPECT_EQ(predicted.time_s, t_gap);
}

TEST(ObjectTrackerTest, LateMeasurementsGiveTheSameResultAsInOrderOnes) {
  RandomStream rng(3);
  std::vector<std::pair<double, Eigen::Vector3d>> measurements;
  for (int k = 0; k < 20; ++k) {
    measurements.emplace_back(
        k / 15.0, Eigen::Vector3d(rng.Normal(0.2, kSigma), 0.0, rng.Normal(1.0, kSigma)));
  }
  ObjectTracker in_order, shuffled;
  for (const auto& [t, z] : measurements) in_order.AddMeasurement(t, z, kCovariance);
  // swap neighbours: every other measurement arrives one frame late
  for (std::size_t i = 0; i + 1 < measurements.size(); i += 2) {
    EXPECT_TRUE(shuffled.AddMeasurement(measurements[i + 1].first, measurements[i + 1].second,
                                        kCovariance));
    EXPECT_TRUE(
        shuffled.AddMeasurement(measurements[i].first, measurements[i].second, kCovariance));
  }
  const double t_end = measurements.back().first;
  EXPECT_LT((in_order.Estimate(t_end).p - shuffled.Estimate(t_end).p).norm(), 1e-9);
  EXPECT_EQ(shuffled.rejected_count(), 0u);
}

TEST(ObjectTrackerTest, TooLateMeasurementsAreRejected) {
  ObjectTracker tracker;  // max_lag_s = 0.5
  tracker.AddMeasurement(0.0, Eigen::Vector3d(0, 0, 1), kCovariance);
  tracker.AddMeasurement(1.0, Eigen::Vector3d(0, 0, 1), kCovariance);
  const Eigen::Vector3d before = tracker.Estimate(1.0).p;
  EXPECT_FALSE(tracker.AddMeasurement(0.2, Eigen::Vector3d(5, 5, 5), kCovariance));
  EXPECT_EQ(tracker.rejected_count(), 1u);
  EXPECT_EQ(tracker.Estimate(1.0).p, before);
}

TEST(ObjectTrackerTest, ALongGapRestartsTheTrack) {
  ObjectTracker tracker;  // reset_after_s = 2
  tracker.AddMeasurement(0.0, Eigen::Vector3d(0, 0, 1), kCovariance);
  tracker.AddMeasurement(0.1, Eigen::Vector3d(0, 0, 1), kCovariance);
  // the object reappears elsewhere after 5 s: the track jumps there instead of averaging
  tracker.AddMeasurement(5.0, Eigen::Vector3d(0.5, 0, 1.2), kCovariance);
  EXPECT_LT((tracker.Estimate(5.0).p - Eigen::Vector3d(0.5, 0, 1.2)).norm(), 1e-9);
}

}  // namespace
}  // namespace kitchensim::perception
