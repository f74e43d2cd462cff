#include <gtest/gtest.h>

#include <cstdio>

#include "tests/sim/acoustics/localization_statistics.h"

namespace kitchensim::sim {
namespace {

// The acceptance figure: 200 random impact positions (floor, counter, table; 0.5-3 m
// from the array) in the 5 x 4 x 2.6 m kitchen with order-2 reflections at 20 dB SNR.
TEST(LocalizationAcceptanceTest, TwoHundredImpactsAt20DbSnr) {
  const LocalizationErrors e = MeasureImpactLocalization(200, 20.0, 0.12, 4242);
  std::printf("200 impacts, 20 dB: %s\n", e.Summary().c_str());
  EXPECT_LE(e.MedianAzimuthDeg(), 3.0);
  EXPECT_LE(e.MedianElevationDeg(), 5.0);
  EXPECT_LE(e.AnglePercentileDeg(0.95), 10.0);
}

// Measured and reported: error against SNR (0-30 dB) and against wall absorption. Missed
// detections count as 180 degrees, so a median past 90 means most events went undetected.
TEST(LocalizationAcceptanceTest, ErrorAgainstSnrAndWallAbsorption) {
  std::printf("snr_db  | result (70 impacts each, wall absorption 0.12)\n");
  for (double snr : {0.0, 5.0, 10.0, 15.0, 20.0, 30.0}) {
    std::printf("%5.0f   | %s\n", snr,
                MeasureImpactLocalization(70, snr, 0.12, 77).Summary().c_str());
  }
  std::printf("alpha   | result (70 impacts each, 20 dB SNR)\n");
  for (double alpha : {0.02, 0.05, 0.12, 0.3, 0.6, 1.0}) {
    std::printf("%5.2f   | %s\n", alpha,
                MeasureImpactLocalization(70, 20.0, alpha, 78).Summary().c_str());
  }
}

}  // namespace
}  // namespace kitchensim::sim
