// The shipped sound classifier (assets/audio/sound_classifier.yaml), both its stages, is, number
// for number, the fit of the deterministic synthetic training set: this test regenerates the set
// and refits it.
// After a change to synthesis or features it fails and writes the new fit next to the build; copy
// that file over the asset (and check the classification test) to update the model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_classifier.h"
#include "sim/acoustics/sound_event_generator.h"

namespace kitchensim::sim {
namespace {

constexpr int kPerComponent = 30;
constexpr std::uint64_t kTrainingSeed = 5005;
// the early window: the shortest whose early class stays within a percentage point of the whole
// event's (early_window_acceptance_test.cpp measures 16 to 96 ms and checks this choice)
constexpr double kEarlyWindow_s = 0.064;

TEST(ClassifierTrainingTest, ShippedClassifierIsTheFitOfTheTrainingSet) {
  const std::string source = KITCHENSIM_SOURCE_DIR;
  const auto array = perception::LoadMicrophoneArray(source + "/assets/robots/head_mics.yaml");
  const auto samples =
      GenerateClassifierTrainingSet(array, kPerComponent, kTrainingSeed, kEarlyWindow_s);
  // nearly every training event is detected (the rest were below the detection threshold)
  EXPECT_GE(samples.size(), 0.9 * kPerComponent * SoundEventComponents().size());
  const perception::SoundClassifier fitted = perception::FitSoundClassifier(samples);
  const std::string comment =
      "The sound classifier: one axis-aligned Gaussian per kind of sound, in two stages: over the\n"
      "features of the whole event (perception/audio/sound_features.h, SoundFeatures; the final\n"
      "report) and, under early, over those of the first window_s after the onset\n"
      "(EarlySoundFeatures; the early report). Fitted (perception::FitSoundClassifier) on the\n"
      "synthetic training set sim::GenerateClassifierTrainingSet(head_mics, " +
      std::to_string(kPerComponent) + " per component, seed " + std::to_string(kTrainingSeed) +
      ",\nearly window " + FormatDouble(kEarlyWindow_s) +
      " s): random events in random kitchens rendered by sim/acoustics and run\n"
      "through the detector. Regenerated and checked by\n"
      "tests/sim/acoustics/classifier_training_test.cpp; the window is chosen by\n"
      "tests/sim/acoustics/early_window_acceptance_test.cpp.";
  const std::string text = perception::SoundClassifierToYaml(fitted, comment);
  const std::string shipped_path = source + "/assets/audio/sound_classifier.yaml";
  const std::string shipped = std::filesystem::exists(shipped_path) ? ReadFile(shipped_path) : "";
  if (shipped != text) {
    WriteFileAtomically("sound_classifier.refit.yaml", text);
    FAIL() << "the shipped classifier differs from the fit of the training set; the new fit is in "
           << std::filesystem::absolute("sound_classifier.refit.yaml");
  }
}

}  // namespace
}  // namespace kitchensim::sim
