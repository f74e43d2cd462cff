#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "common/random.h"
#include "perception/audio/microphone_array.h"
#include "perception/audio/multichannel_audio.h"
#include "perception/audio/sound_classifier.h"
#include "perception/audio/sound_event_detector.h"
#include "sim/acoustics/acoustic_scene.h"

namespace kitchensim::sim {

/// Labelled recordings of single random sound events in a kitchen, heard by a robot's head
/// array: the synthetic data the sound classifier is fitted on and localisation and
/// classification are measured with. Everything is drawn from the RandomStream passed in.
///
/// Scene: the room of the config; the robot stands at (2, 2) facing +x (yaw drawn in +-30 deg),
/// the array 1.35 m high and pitched 15 deg down towards the workspace.
/// - impact_<material>: a prop of that material (mass and drop height drawn for the kind of
///   object) falls on the floor (stone), the counter (stone, 0.9 m) or the table (wood, 0.75 m),
///   0.5-3 m from the array, within +-120 deg of the robot's heading; 70 % of the falls bounce
///   (a train of ever smaller hits) and 40 % tip over once more 0.1-0.4 s later. The truth is
///   the first hit.
/// - alarm: a beeper (1.5-4 kHz, beeps of 0.1-0.4 s, gaps of 0.1-0.4 s, 3-6 beeps) on the
///   counter, 1-3 m away.
/// - clatter, speech: from outside the workspace, 2.5-4 m away, 0.8-1.8 m high.
struct LabelledRecording {
  std::string component;  ///< "impact_wood", ..., "alarm", "clatter", "speech"
  perception::SoundClass sound_class = perception::SoundClass::kImpact;
  perception::MultichannelAudio audio;  ///< [Pa], from time 0
  SoundSourceRecord truth;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  Eigen::Vector3d u_M = Eigen::Vector3d::UnitX();  ///< true direction of the source in M
  double arrival_time_s = 0.0;  ///< when the direct sound reaches the nearest microphone
  double snr_db = 0.0;          ///< the SNR of the localisation window as rendered (see below)
};

/// The component names, in training order.
std::vector<std::string> SoundEventComponents();

/// Renders one random event of `component` (from SoundEventComponents()).
/// With `snr_db`, the event is rendered without noise and the scene's background and self-noise
/// are added scaled so that the mean power over the array of the clean signal in the 32 ms from
/// 4 ms before the direct sound's arrival, over the noise power, is snr_db; without it, noise is
/// at the config's levels and snr_db reports the resulting ratio.
/// @throws std::invalid_argument for an unknown component.
/// The recording ends `max_event_s` after the event's start plus 0.45 s (the detector's hangover).
LabelledRecording RenderRandomSoundEvent(const std::string& component,
                                         const perception::MicrophoneArray& array,
                                         const AcousticSceneConfig& config,
                                         std::optional<double> snr_db, RandomStream& random,
                                         double max_event_s = 1.6);

/// A kitchen drawn for training and evaluation: wall absorption 0.05-0.4, background noise
/// 30-50 dB SPL with coherence 0.3-0.9, the rest as `base`.
AcousticSceneConfig RandomKitchenConfig(const AcousticSceneConfig& base, RandomStream& random);

/// Recording `index` of `component` in the set drawn from `seed`: a RandomKitchenConfig() and a
/// RenderRandomSoundEvent() at its natural noise (or at `snr_db`), both drawn from the stream
/// DeriveSeed(DeriveSeed(seed, component), index), so that a set does not depend on the order of
/// generation and the same events can be heard at another SNR.
LabelledRecording RenderSetRecording(const std::string& component, int index, std::uint64_t seed,
                                     const perception::MicrophoneArray& array,
                                     std::optional<double> snr_db = std::nullopt,
                                     double max_event_s = 1.6);

/// The detected event of a recording: the one whose onset is within 50 ms of the direct sound's
/// arrival (the first such report of `events`), or nothing when the detector missed it.
std::optional<perception::SoundEvent> MatchEvent(const LabelledRecording& recording,
                                                 const std::vector<perception::SoundEvent>& events);

/// The features of both classifier stages of a recording's event, with the early window
/// `early_window_s`: the recording run through the detector, its matched final report; nothing
/// when the detector missed it.
std::optional<perception::LabelledFeatures> DetectLabelledFeatures(
    const LabelledRecording& recording, const perception::MicrophoneArray& array,
    double early_window_s);

/// The synthetic training set of the sound classifier: RenderSetRecording() 0 to
/// `per_component` - 1 of every component, the features of each detected event
/// (DetectLabelledFeatures()) with the early window `early_window_s`.
std::vector<perception::LabelledFeatures> GenerateClassifierTrainingSet(
    const perception::MicrophoneArray& array, int per_component, std::uint64_t seed,
    double early_window_s);

}  // namespace kitchensim::sim
