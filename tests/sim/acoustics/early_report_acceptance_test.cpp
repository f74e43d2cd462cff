// The early report's latency and class over 600 random events (60 of each of the ten kinds: falls
// of every material, alarms, clatter, speech), seed 2468 (neither the training set's nor the
// evaluation set's), at 20 dB SNR and at 10 dB: the time from the direct sound's arrival at the
// array to the early report (the end of the 10 ms block it came with), median and 95th
// percentile, and both reports' confusion. Budget: 120 ms from the arrival, so that the task
// engine decides TA, TB or TC within 150 ms of the onset.
#include <gtest/gtest.h>

#include <cstdio>

#include "perception/audio/sound_classifier.h"
#include "tests/sim/acoustics/report_statistics.h"

namespace kitchensim::sim {
namespace {

constexpr double kBudget_s = 0.120;

class EarlyReportAcceptanceTest : public ::testing::TestWithParam<double> {};

TEST_P(EarlyReportAcceptanceTest, SixHundredEventsReportedEarlyWithinTheBudget) {
  const double snr_db = GetParam();
  const auto classifier = perception::LoadSoundClassifier(std::string(KITCHENSIM_SOURCE_DIR) +
                                                          "/assets/audio/sound_classifier.yaml");
  const ReportStatistics s = MeasureReports(classifier, 60, 2468, snr_db);
  std::printf("%.0f dB SNR: %s\n%s", snr_db, s.Summary().c_str(), s.ConfusionTable().c_str());
  EXPECT_EQ(s.early_latency_s.size(), 600u);  // every event detected
  EXPECT_LE(s.LatencyPercentileS(0.5), kBudget_s);
  EXPECT_LE(s.LatencyPercentileS(0.95), kBudget_s);
  EXPECT_GE(s.early_correct, 0.95 * s.total);
  EXPECT_GE(s.final_correct, 0.95 * s.total);
}

INSTANTIATE_TEST_SUITE_P(Snr, EarlyReportAcceptanceTest, ::testing::Values(20.0, 10.0),
                         [](const auto& info) {
                           return std::to_string(static_cast<int>(info.param)) + "dB";
                         });

}  // namespace
}  // namespace kitchensim::sim
