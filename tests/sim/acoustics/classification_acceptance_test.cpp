#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_classifier.h"
#include "perception/audio/sound_event_detector.h"
#include "sim/acoustics/sound_event_generator.h"

namespace kitchensim::sim {
namespace {

// 300 random events (30 of each of the ten kinds), seed 9090 (the training set uses 5005).
TEST(ClassificationAcceptanceTest, ThreeHundredRandomEventsAtLeast95PercentCorrect) {
  const std::string source = KITCHENSIM_SOURCE_DIR;
  const auto array = perception::LoadMicrophoneArray(source + "/assets/robots/head_mics.yaml");
  const auto classifier =
      perception::LoadSoundClassifier(source + "/assets/audio/sound_classifier.yaml");
  int correct = 0, total = 0;
  std::map<std::string, std::map<std::string, int>> confusion;
  for (const std::string& component : SoundEventComponents()) {
    for (int k = 0; k < 30; ++k) {
      RandomStream random(DeriveSeed(DeriveSeed(9090, component), static_cast<std::uint64_t>(k)));
      const AcousticSceneConfig config = RandomKitchenConfig(AcousticSceneConfig{}, random);
      const LabelledRecording rec =
          RenderRandomSoundEvent(component, array, config, std::nullopt, random);
      const auto event =
          MatchEvent(rec, perception::DetectSoundEvents(rec.audio, array, classifier));
      const std::string got =
          event ? std::string(perception::SoundClassName(event->classification.sound_class))
                : "missed";
      ++confusion[component][got];
      correct += got == perception::SoundClassName(rec.sound_class);
      ++total;
    }
  }
  std::printf("classification: %d / %d correct (%.1f %%)\n", correct, total,
              100.0 * correct / total);
  for (const auto& [component, row] : confusion) {
    std::printf("  %-18s", component.c_str());
    for (const auto& [label, n] : row) std::printf(" %s %d", label.c_str(), n);
    std::printf("\n");
  }
  EXPECT_GE(total, 300);
  EXPECT_GE(correct, 0.95 * total);
}

}  // namespace
}  // namespace kitchensim::sim
