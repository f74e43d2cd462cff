// How long the early window must be: the early classifier fitted on the training set (seed 5005,
// 30 per component) with windows of 16 to 96 ms, each measured on the evaluation set (seed 9090,
// 30 per component) at its natural noise, at 20 dB and at 10 dB SNR. The shipped window
// (assets/audio/sound_classifier.yaml, early.window_s) must be the shortest of them whose early
// class is, in every condition, within a percentage point of the whole-event class's accuracy:
// an early class that is wrong fires the wrong transition until the final report corrects it.
// (At 40 ms the decay fit, which needs three frames after the loudest, has two in some events and
// three in others: a feature in two clusters that one Gaussian per component fits badly.)
#include <gtest/gtest.h>

#include <cstdio>

#include "perception/audio/sound_classifier.h"
#include "tests/sim/acoustics/report_statistics.h"

namespace kitchensim::sim {
namespace {

TEST(EarlyWindowAcceptanceTest, AccuracyAndLatencyAgainstTheWindow) {
  const perception::MicrophoneArray array = HeadArray();
  const std::vector<double> windows = {0.016, 0.024, 0.032, 0.040, 0.048,
                                       0.056, 0.064, 0.080, 0.096};
  // one pass over the training recordings: the features of every window
  std::vector<std::vector<perception::LabelledFeatures>> training(windows.size());
  for (const std::string& component : SoundEventComponents()) {
    for (int k = 0; k < 30; ++k) {
      const LabelledRecording recording = RenderSetRecording(component, k, 5005, array);
      for (std::size_t w = 0; w < windows.size(); ++w) {
        if (auto s = DetectLabelledFeatures(recording, array, windows[w])) {
          training[w].push_back(std::move(*s));
        }
      }
    }
  }
  std::vector<perception::SoundClassifier> classifiers;
  for (const auto& samples : training)
    classifiers.push_back(perception::FitSoundClassifier(samples));

  const std::vector<std::optional<double>> conditions = {std::nullopt, 20.0, 10.0};
  std::vector<std::vector<ReportStatistics>> statistics(
      conditions.size(), std::vector<ReportStatistics>(windows.size()));
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    for (const std::string& component : SoundEventComponents()) {
      for (int k = 0; k < 30; ++k) {
        const LabelledRecording recording =
            RenderSetRecording(component, k, 9090, array, conditions[c]);
        for (std::size_t w = 0; w < windows.size(); ++w) {
          statistics[c][w].Add(recording, perception::DetectSoundEvents(
                                              recording.audio, array, classifiers[w], {},
                                              perception::SoundEventReports::kEarlyAndFinal));
        }
      }
    }
  }
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    std::printf("evaluation set, %s:\n",
                conditions[c]
                    ? (std::to_string(static_cast<int>(*conditions[c])) + " dB SNR").c_str()
                    : "natural noise");
    for (std::size_t w = 0; w < windows.size(); ++w) {
      std::printf("  window %3.0f ms: %s\n", 1e3 * windows[w], statistics[c][w].Summary().c_str());
    }
  }
  for (std::size_t w = 0; w < windows.size(); ++w) {
    std::printf("window %.0f ms, natural noise:\n%s", 1e3 * windows[w],
                statistics[0][w].ConfusionTable().c_str());
  }

  const auto keeps_the_class = [&](std::size_t w) {
    for (const auto& condition : statistics) {
      const ReportStatistics& s = condition[w];
      if (s.early_correct < s.final_correct - 0.01 * s.total) return false;
    }
    return true;
  };
  const double shipped_s = perception::LoadSoundClassifier(std::string(KITCHENSIM_SOURCE_DIR) +
                                                           "/assets/audio/sound_classifier.yaml")
                               .early.window_s;
  std::size_t shortest = windows.size();
  for (std::size_t w = windows.size(); w-- > 0;) {
    if (keeps_the_class(w)) shortest = w;
  }
  ASSERT_LT(shortest, windows.size()) << "no window keeps the class";
  EXPECT_EQ(shipped_s, windows[shortest])
      << "the shortest window that keeps the class is " << 1e3 * windows[shortest] << " ms";
}

}  // namespace
}  // namespace kitchensim::sim
