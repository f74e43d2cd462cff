#include <gtest/gtest.h>

#include <cstdio>

#include "perception/audio/sound_classifier.h"
#include "tests/sim/acoustics/report_statistics.h"

namespace kitchensim::sim {
namespace {

// Random events of every kind (impacts of every material, alarms, clatter, speech) in random
// kitchens at their natural noise, drawn from a seed other than the training set's, classified
// by the shipped classifier in both reports. An event the detector misses counts as wrong.
// The issue asks for 95 % over at least 300 events (classification_acceptance_test.cpp); here a
// 40-event sample of the same distribution, where 95 % means at most two errors, for the final
// (whole-event) class and for the early one.
TEST(ClassificationTest, FortyRandomEventsAreClassifiedCorrectlyEarlyAndFinal) {
  const auto classifier = perception::LoadSoundClassifier(std::string(KITCHENSIM_SOURCE_DIR) +
                                                          "/assets/audio/sound_classifier.yaml");
  const ReportStatistics s = MeasureReports(classifier, 4, 777, std::nullopt);
  std::printf("%s\n%s", s.Summary().c_str(), s.ConfusionTable().c_str());
  EXPECT_EQ(s.total, 40);
  EXPECT_GE(s.final_correct, 38);
  EXPECT_GE(s.early_correct, 38);
}

}  // namespace
}  // namespace kitchensim::sim
