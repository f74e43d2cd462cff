#include <gtest/gtest.h>

#include <cstdio>

#include "tests/sim/acoustics/localization_statistics.h"

namespace kitchensim::sim {
namespace {

// The figure on a deterministic 35-event subset (five impacts of each material) of the
// acceptance test's 200: in the 5 x 4 x 2.6 m kitchen with order-2 image sources at 20 dB SNR,
// median azimuth error <= 3 deg, median elevation error <= 5 deg, 95th percentile <= 10 deg.
TEST(LocalizationTest, ImpactsInTheKitchenAt20DbSnr) {
  const LocalizationErrors e = MeasureImpactLocalization(35, 20.0, 0.12, 20261212);
  std::printf("%s\n", e.Summary().c_str());
  EXPECT_EQ(e.missed, 0);
  EXPECT_LE(e.MedianAzimuthDeg(), 3.0);
  EXPECT_LE(e.MedianElevationDeg(), 5.0);
  EXPECT_LE(e.AnglePercentileDeg(0.95), 10.0);
}

}  // namespace
}  // namespace kitchensim::sim
