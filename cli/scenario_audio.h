#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "common/yaml_node.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_classifier.h"
#include "sim/acoustics/acoustic_scene.h"
#include "sim/acoustics/sound_sources.h"
#include "sim/scene/scene.h"

namespace kitchensim::cli {

/// A sound the scenario schedules besides the impacts the physics makes.
using ScenarioSound = std::variant<sim::AlarmSource, sim::UnknownSource>;

/// The acoustics of a scenario (model, immutable after loading): the `audio:` key. Format (YAML,
/// every key optional):
///   audio:
///     enabled: true                    false: no microphone array in the episode
///     sample_rate_hz: 16000            default: the array file's rate; a multiple of 100 Hz
///     reflection_order: 2              image-source order, 0 (free field) to 4
///     background_level_db_spl: 35      diffuse background [dB SPL]; below -100: none
///     background_coherence: 0.7        share arriving as plane waves, [0, 1]
///     self_noise_db_spl: 30            each microphone's self-noise [dB SPL]; below -100: none
///     array: ../robots/head_mics.yaml  the array geometry, relative to the scenario file
///     array_node: head_mics            the scene node whose frame is the array frame M
///                                      (both default to the first robot's microphone array in
///                                      its sensors file, sim/scene/robot_sensors.h)
///     classifier: ../audio/sound_classifier.yaml   (default: assets/audio/sound_classifier.yaml)
///     sounds:
///       - alarm: {time: 3.0, node: microwave, frequency_hz: 2500, harmonic_fraction: 0.1,
///                 beep_s: 0.2, gap_s: 0.2, beep_count: 4, amplitude_pa: 0.2}
///       - unknown: {time: 5.0, position: [-3.0, 1.5, 1.2], kind: speech, duration_s: 1.0,
///                   amplitude_pa: 0.1}
/// A sound is at `position` [m, world] or at the origin of scene node `node` at load time (one
/// of the two); the other keys default as in sim::AlarmSource and sim::UnknownSource; `time`
/// [s] is when it starts. The room is the scene's (sim::RoomFromScene), or the standard kitchen
/// when the scene tags no room.
///
/// Without an `audio:` key the episode has the robot's array when its sensors file has one; with
/// one, the scene must have the array node.
struct ScenarioAudio {
  bool enabled = false;  ///< true when the episode renders and listens
  sim::AcousticSceneConfig acoustics;
  std::filesystem::path array_file;
  perception::MicrophoneArray array;
  std::string array_node;     ///< empty: no array
  int array_node_index = -1;  ///< in the scene; -1 when the scene has no such node
  std::filesystem::path classifier_file;
  std::shared_ptr<const perception::SoundClassifier> classifier;
  std::vector<ScenarioSound> sounds;  ///< in file order
};

/// Reads a scenario's `audio:` key (`audio` null when the key is absent).
/// When `base` read the same array and classifier files, its loaded classifier is shared.
/// @throws InputError with file, line and key: unknown keys, values out of range, unreadable
///         array or classifier files, unknown nodes.
ScenarioAudio ReadScenarioAudio(const YamlNode* audio, const sim::Scene& scene,
                                const ScenarioAudio* base = nullptr);

}  // namespace kitchensim::cli
