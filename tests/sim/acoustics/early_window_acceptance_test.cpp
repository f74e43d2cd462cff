// How long the early window must be: the early classifier fitted on the training set (seed 5005,
// 30 per component) with windows of 16 to 96 ms, each measured on the evaluation set (seed 9090,
// 30 per component) at its natural noise, at 20 dB and at 10 dB SNR. The shipped window
// (assets/audio/sound_classifier.yaml, early.window_s) is the shortest whose early class is as
// accurate as the bar the whole-event class is held to (95 %); see README "Measured figures".
#include <gtest/gtest.h>

#include <cstdio>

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
}

}  // namespace
}  // namespace kitchensim::sim
