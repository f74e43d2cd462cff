#include "sim/sensors/tactile_array.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kitchensim::sim {
namespace {

// A can's side pressed against a flat pad: a vertical line of contact points at x.
std::vector<PadContact> LineAt(double x, double force_N) {
  std::vector<PadContact> line;
  for (const double y : {-0.008, -0.003, 0.003, 0.008}) {
    line.push_back({Eigen::Vector3d(x, y, 0.002), 0.25 * force_N});
  }
  return line;
}

TEST(TactileArrayTest, ASymmetricLoadWithoutNoiseCentresExactly) {
  TactileArraySpec spec;
  spec.noise_N = 0.0;
  RandomStream noise(1);
  const TactileReading r = ReadTactileArray(spec, LineAt(0.0, 20.0), noise);
  ASSERT_TRUE(r.centre_P);
  EXPECT_NEAR(r.centre_P->x(), 0.0, 1e-12);
  EXPECT_NEAR(r.centre_P->y(), 0.0, 1e-12);
  EXPECT_NEAR(r.total_N, 20.0, 0.2);  // only the Gaussian tails past the grid's edge are lost
}

// The array's own share of the accuracy the kitchen robot's sensors file states (0.3 mm): the
// RMS error of the centre along the pad over line contacts anywhere within 4 mm of its middle
// (where a grasp closing on a target estimate leaves the object), grip forces from 10 to 40 N,
// with noise: 0.13 mm, half the stated figure at most (the rest is the grasp's, GraspTest).
TEST(TactileArrayTest, ALineContactsCentreIsGoodToTheStatedAccuracy) {
  const TactileArraySpec spec;
  RandomStream noise(7), where(8);
  double sum2 = 0.0, worst = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double x = where.Uniform(-0.004, 0.004);
    const TactileReading r = ReadTactileArray(spec, LineAt(x, where.Uniform(10.0, 40.0)), noise);
    ASSERT_TRUE(r.centre_P);
    const double e = r.centre_P->x() - x;
    sum2 += e * e;
    worst = std::max(worst, std::abs(e));
  }
  const double rms = std::sqrt(sum2 / n);
  EXPECT_LT(rms, 0.5 * spec.accuracy_m);
  EXPECT_GT(rms, 0.0001);  // a 3.4 mm grid cannot do much better than this
  RecordProperty("rms_um", std::to_string(rms * 1e6));
  RecordProperty("worst_um", std::to_string(worst * 1e6));
}

TEST(TactileArrayTest, ALightTouchOrAnUntouchedPadReportsNoCentre) {
  const TactileArraySpec spec;
  RandomStream noise(3);
  EXPECT_FALSE(ReadTactileArray(spec, {}, noise).centre_P);
  EXPECT_FALSE(ReadTactileArray(spec, LineAt(0.0, 0.2), noise).centre_P);
  // a load beyond the grid's edge never reaches the taxels
  EXPECT_FALSE(ReadTactileArray(spec, LineAt(0.05, 20.0), noise).centre_P);
}

}  // namespace
}  // namespace kitchensim::sim
