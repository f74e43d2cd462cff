#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "perception/audio/sound_features.h"

namespace kitchensim::perception {

/// What a sound event is, as the case study's transitions need it: an object fell (TA), an
/// unknown sound (TB), an alarm (TC).
enum class SoundClass { kImpact = 0, kAlarm = 1, kUnknown = 2 };
inline constexpr int kSoundClassCount = 3;

std::string_view SoundClassName(SoundClass sound_class);  ///< "impact", "alarm", "unknown"
std::optional<SoundClass> SoundClassFromName(std::string_view name);

struct SoundClassification {
  SoundClass sound_class = SoundClass::kUnknown;
  double confidence = 0.0;                            ///< the posterior of sound_class, in [1/3, 1]
  std::array<double, kSoundClassCount> posteriors{};  ///< per class, summing to 1
};

/// A transparent classifier: a mixture of axis-aligned Gaussians over the features
/// (SoundFeatures::AsVector()), one component per kind of sound (impacts of each material, beeps,
/// clatter, speech-like noise), each labelled with its class. The class posterior is the sum of
/// its components' posteriors (equal class priors); the confidence is the winner's posterior.
///
/// It has two stages, each such a mixture, fitted on the same training set: the whole-event
/// classifier (the final report of an event, when it has ended) and the early classifier over
/// the features of a fixed window after the onset (EarlySoundFeatures::AsVector(); the early
/// report, while the event goes on). The window belongs to the early stage: its mixture was
/// fitted on features of that window and means nothing for another.
///
/// Parameters live in a YAML file (assets/audio/sound_classifier.yaml):
///   features: [names, in SoundFeatures::FeatureNames() order]
///   components:
///     - {name: text, class: impact|alarm|unknown, mean: [...], stddev: [...]}
///   early:
///     window_s: 0.064     (in [0.001, 0.5]; the detector reports this long after the onset)
///     features: [names, in EarlySoundFeatures::FeatureNames() order]
///     components: [as above, over the early features]
struct SoundClassifier {
  struct Component {
    std::string name;
    SoundClass sound_class = SoundClass::kUnknown;
    std::vector<double> mean;
    std::vector<double> stddev;
  };
  struct Early {
    double window_s = 0.0;  ///< the early window [s] after the onset its features come from
    std::vector<Component> components;
  };
  std::vector<Component> components;  ///< the whole-event stage
  Early early;

  SoundClassification Classify(const SoundFeatures& features) const;
  SoundClassification ClassifyEarly(const EarlySoundFeatures& features) const;
};

/// A classifier that detects but does not tell classes apart: one neutral component per class
/// (zero means, unit spreads) in both stages, with the early window `early_window_s`. For
/// measuring features, onsets and directions, where the classes are not used.
SoundClassifier UninformativeSoundClassifier(double early_window_s);

/// @throws InputError naming file, line and key when the file is malformed: unknown keys, an
///         unknown class, feature names that differ from FeatureNames(), wrong vector lengths,
///         a non-positive standard deviation, a class without a component, a missing early
///         section or an early window outside [0.001, 0.5] s.
SoundClassifier LoadSoundClassifier(const std::filesystem::path& path);
SoundClassifier ParseSoundClassifier(const std::string& yaml_text, const std::string& name);

/// The YAML text of a classifier (numbers in shortest round-trip form).
std::string SoundClassifierToYaml(const SoundClassifier& classifier, const std::string& comment);

/// A labelled training sample: the features of one detected event, of both stages.
struct LabelledFeatures {
  std::string component;  ///< the kind of sound ("impact_metal", "speech", ...)
  SoundClass sound_class;
  SoundFeatures features;
  EarlySoundFeatures early_features;
};

/// Fits one component per distinct `component` name (in order of first appearance) in each
/// stage: the mean and the standard deviation of each feature, the latter floored at
/// `min_stddev` so that a feature that happens not to vary in the training set does not veto
/// everything else. The early window is the samples' (early_features.window_s).
/// @throws std::invalid_argument when there are no samples or their early windows differ.
SoundClassifier FitSoundClassifier(const std::vector<LabelledFeatures>& samples,
                                   double min_stddev = 0.05);

}  // namespace kitchensim::perception
