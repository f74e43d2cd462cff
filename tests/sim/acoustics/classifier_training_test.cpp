// The shipped sound classifier (assets/audio/sound_classifier.yaml) is, number for number, the
// fit of the deterministic synthetic training set: this test regenerates the set and refits it.
// After a change to synthesis or features it fails and writes the new fit next to the build; copy
// that file over the asset (and check the classification test) to update the model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/atomic_file.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_classifier.h"
#include "sim/acoustics/sound_event_generator.h"

namespace kitchensim::sim {
namespace {

constexpr int kPerComponent = 30;
constexpr std::uint64_t kTrainingSeed = 5005;

TEST(ClassifierTrainingTest, ShippedClassifierIsTheFitOfTheTrainingSet) {
  const std::string source = KITCHENSIM_SOURCE_DIR;
  const auto array = perception::LoadMicrophoneArray(source + "/assets/robots/head_mics.yaml");
  const auto samples = GenerateClassifierTrainingSet(array, kPerComponent, kTrainingSeed);
  // nearly every training event is detected (the rest were below the detection threshold)
  EXPECT_GE(samples.size(), 0.9 * kPerComponent * SoundEventComponents().size());
  const perception::SoundClassifier fitted = perception::FitSoundClassifier(samples);
  const std::string comment =
      "The sound classifier: one axis-aligned Gaussian per kind of sound over the features of\n"
      "perception/audio/sound_features.h. Fitted (perception::FitSoundClassifier) on the "
      "synthetic\n"
      "training set sim::GenerateClassifierTrainingSet(head_mics, " +
      std::to_string(kPerComponent) + " per component, seed " + std::to_string(kTrainingSeed) +
      "):\n"
      "random events in random kitchens rendered by sim/acoustics and run through the detector.\n"
      "Regenerated and checked by tests/sim/acoustics/classifier_training_test.cpp.";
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
