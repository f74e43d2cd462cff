#include <gtest/gtest.h>

#include <cstdio>

#include "perception/audio/sound_classifier.h"
#include "tests/sim/acoustics/report_statistics.h"

namespace kitchensim::sim {
namespace {

// 300 random events (30 of each of the ten kinds), seed 9090 (the training set uses 5005), at
// their natural noise: the final (whole-event) class and the early class of the shipped
// classifier, each at least 95 % correct, with both confusions printed.
TEST(ClassificationAcceptanceTest, ThreeHundredRandomEventsAtLeast95PercentCorrect) {
  const auto classifier = perception::LoadSoundClassifier(std::string(KITCHENSIM_SOURCE_DIR) +
                                                          "/assets/audio/sound_classifier.yaml");
  const ReportStatistics s = MeasureReports(classifier, 30, 9090, std::nullopt);
  std::printf("%s\n%s", s.Summary().c_str(), s.ConfusionTable().c_str());
  EXPECT_GE(s.total, 300);
  EXPECT_GE(s.final_correct, 0.95 * s.total);
  EXPECT_GE(s.early_correct, 0.95 * s.total);
}

}  // namespace
}  // namespace kitchensim::sim
