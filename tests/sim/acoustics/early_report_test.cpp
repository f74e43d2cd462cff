// The listener's budget: an object falling at 20 dB SNR is reported as an impact, with its
// direction, within 120 ms of its sound's arrival (the task engine's target is 150 ms from the
// onset to the transition, with 10 ms control ticks and 10 ms audio blocks after the report).
#include <gtest/gtest.h>

#include <cstdio>

#include "perception/audio/sound_classifier.h"
#include "tests/sim/acoustics/report_statistics.h"

namespace kitchensim::sim {
namespace {

constexpr double kBudget_s = 0.120;

// one fall of a prop of each material, random in position, mass, height, bounces and kitchen
TEST(EarlyReportTest, FallAt20DbIsAnImpactWithin120MsOfItsArrival) {
  const perception::MicrophoneArray array = HeadArray();
  const auto classifier = perception::LoadSoundClassifier(std::string(KITCHENSIM_SOURCE_DIR) +
                                                          "/assets/audio/sound_classifier.yaml");
  for (const std::string material :
       {"impact_wood", "impact_ceramic", "impact_metal", "impact_glass", "impact_plastic",
        "impact_cardboard", "impact_stone"}) {
    // the early report needs only the start of the fall: 0.3 s of it
    const LabelledRecording fall = RenderSetRecording(material, 0, 4321, array, 20.0, 0.3);
    const auto reports = perception::DetectSoundEvents(
        fall.audio, array, classifier, {}, perception::SoundEventReports::kEarlyAndFinal);
    ASSERT_FALSE(reports.empty()) << material;
    const perception::SoundEvent& early = reports.front();
    ASSERT_EQ(early.stage, perception::SoundEventStage::kEarly) << material;
    std::printf("%-16s onset %+5.1f ms, early report %5.1f ms after the arrival: %s (%.2f)\n",
                material.c_str(), 1e3 * (early.time_s - fall.arrival_time_s),
                1e3 * (early.reported_s - fall.arrival_time_s),
                std::string(perception::SoundClassName(early.classification.sound_class)).c_str(),
                early.classification.confidence);
    EXPECT_NEAR(early.time_s, fall.arrival_time_s, 0.01) << material;
    EXPECT_LE(early.reported_s - fall.arrival_time_s, kBudget_s) << material;
    EXPECT_EQ(early.classification.sound_class, perception::SoundClass::kImpact) << material;
    // the direction is the final report's (the localisation window is long in by then): within
    // the localisation test's 10 degree 95th percentile at 20 dB
    EXPECT_LT(perception::AngleBetween(early.direction.u_M, fall.u_M) * 180 / M_PI, 10.0)
        << material;
  }
}

}  // namespace
}  // namespace kitchensim::sim
