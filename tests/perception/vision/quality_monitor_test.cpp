#include "perception/vision/quality_monitor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/random.h"

namespace kitchensim::perception {
namespace {

VisualEstimate Detection(double t, const Eigen::Vector3d& p) {
  VisualEstimate e;
  e.time_s = t;
  e.detected = true;
  e.p_CO = p;
  e.features.noise_m = 0.123;  // what a localizer predicts from one frame
  return e;
}

VisualEstimate Miss(double t) {
  VisualEstimate e;
  e.time_s = t;
  return e;
}

TEST(VisualQualityMonitorTest, AvailabilityFollowsFreshnessOverNFrames) {
  QualityMonitorOptions options;
  options.fresh_frames = 3;
  VisualQualityMonitor monitor(options);
  std::vector<double> availability;
  for (int k = 0; k < 8; ++k) {
    VisualEstimate e = k < 2 ? Detection(k, Eigen::Vector3d(0, 0, 1)) : Miss(k);
    monitor.Update(e, true);
    availability.push_back(e.features.availability);
  }
  // fresh while the last detection is one of the last 3 frames
  EXPECT_EQ(availability, (std::vector<double>{1, 1, 1, 1, 0, 0, 0, 0}));
}

// While a measurement is fresh, a frame without a detection keeps the last detection's working
// range and noise: the decision unit judges the measurement it still acts on, not an empty frame.
TEST(VisualQualityMonitorTest, FreshMissKeepsTheLastDetectionsFeatures) {
  QualityMonitorOptions options;
  options.fresh_frames = 2;
  VisualQualityMonitor monitor(options);
  VisualEstimate hit = Detection(0, Eigen::Vector3d(0, 0, 1));
  hit.features.range_m = 1.0;
  hit.features.range_normalized = 0.4;
  monitor.Update(hit, true);
  VisualEstimate fresh_miss = Miss(1);
  monitor.Update(fresh_miss, true);
  EXPECT_TRUE(fresh_miss.features.fresh);
  EXPECT_DOUBLE_EQ(fresh_miss.features.range_normalized, 0.4);
  EXPECT_DOUBLE_EQ(fresh_miss.features.noise_m, 0.123);
  VisualEstimate stale_miss = Miss(2);
  monitor.Update(stale_miss, true);
  EXPECT_FALSE(stale_miss.features.fresh);
  EXPECT_TRUE(std::isnan(stale_miss.features.range_normalized));
}

TEST(VisualQualityMonitorTest, LinkDownMeansNoAvailabilityEvenWithAnEstimate) {
  VisualQualityMonitor monitor;
  VisualEstimate e = Detection(0.0, Eigen::Vector3d(0, 0, 1));
  monitor.Update(e, false);
  EXPECT_FALSE(e.features.link_up);
  EXPECT_EQ(e.features.availability, 0.0);
}

TEST(VisualQualityMonitorTest, NoiseIsTheSpreadOfRecentEstimates) {
  VisualQualityMonitor monitor;  // window 5
  RandomStream rng(4);
  constexpr double kSigma = 0.01;
  double last_noise = 0.0;
  std::vector<double> noise;
  for (int k = 0; k < 400; ++k) {
    VisualEstimate e =
        Detection(k, Eigen::Vector3d(0, 0, 1) + Eigen::Vector3d(0, 0, rng.Normal(0, kSigma)));
    monitor.Update(e, true);
    if (k < 2) {
      EXPECT_EQ(e.features.noise_m, 0.123);  // fewer than 3: the localizer's own value
    }
    if (k >= 4) noise.push_back(e.features.noise_m);
    last_noise = e.features.noise_m;
  }
  double mean = 0.0;
  for (double n : noise) mean += n;
  mean /= static_cast<double>(noise.size());
  // the sample standard deviation of 5 draws averages c4(5) sigma = 0.94 sigma
  EXPECT_NEAR(mean, 0.94 * kSigma, 0.1 * kSigma);
  EXPECT_GT(last_noise, 0.0);
}

}  // namespace
}  // namespace kitchensim::perception
