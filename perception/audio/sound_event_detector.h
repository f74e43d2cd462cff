#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "perception/audio/microphone_array.h"
#include "perception/audio/multichannel_audio.h"
#include "perception/audio/sound_classifier.h"
#include "perception/audio/sound_features.h"
#include "perception/audio/srp_phat.h"

namespace kitchensim::perception {

/// One detected sound: when, from where (array frame M), what, and how much to trust it.
///
/// Quality features, the inputs of the microphone array's fuzzy quality
/// (assets/fuzzy/microphone_array_quality.fll), under these names:
///   snr_db          estimated signal-to-noise ratio [dB] of the event's start: the mean power
///                   over the array in the 32 ms from 4 ms before the onset minus the tracked
///                   noise floor, over that floor;
///                   clamped to [-20, 60]; about 0 when the event barely rises over the noise.
///   peak_sharpness  how unambiguous the SRP-PHAT peak is, in [0, 1] (DirectionEstimate).
struct SoundEvent {
  double time_s = 0.0;          ///< onset time in the recording's (or episode's) clock [s]
  double duration_s = 0.0;      ///< until the level fell back to the noise (capped by max_event_s)
  DirectionEstimate direction;  ///< azimuth and elevation in the array frame M
  /// Trust in the direction, in [0, 1]: peak_sharpness times a logistic of snr_db (0.5 at 5 dB,
  /// 2 dB wide): a sharp peak means little when the event is buried in noise.
  double direction_confidence = 0.0;
  SoundClassification classification;
  double snr_db = 0.0;
  double peak_sharpness = 0.0;
  SoundFeatures features;
};

/// The direction of an event in the world, given the array's pose then: u_W = R_WM u_M, and its
/// azimuth and elevation about the world's z axis [rad].
struct WorldDirection {
  Eigen::Vector3d u_W;
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
};
WorldDirection ToWorld(const DirectionEstimate& direction, const Eigen::Isometry3d& X_WM);

/// Finds sound events in a multichannel stream and localises and classifies each one, block by
/// block as the episode loop delivers audio, or on a whole recording (DetectSoundEvents()).
///
/// Onsets: the frame level (mean power over the array of 16 ms frames every 8 ms) against a noise
/// floor tracked as a running minimum that may rise by at most 2 dB/s: an onset is a frame at
/// least onset_threshold_db over the floor that rose by rise_db within three frames. The event
/// lasts while the level stays active_threshold_db over the floor (bridging gaps of hangover_s)
/// and at most max_event_s. While one long sound goes on (an alarm), a new onset must be
/// retrigger_db louder than the loudest frame so far (fading by region_decay_db_per_s); an onset
/// that much louder than the whole open event ends it and begins its own (a fall while a glass
/// still rings). Direction: SRP-PHAT on a window of localisation_window_s from just before the
/// onset (the direct sound precedes its reflections). Class: the classifier on features of the
/// whole event. An event is delivered when it ends.
class SoundEventDetector {
 public:
  struct Options {
    double onset_threshold_db = 7.5;
    double rise_db = 6.0;
    double active_threshold_db = 6.0;
    double hangover_s = 0.3;
    double max_event_s = 1.5;
    double retrigger_db = 6.0;
    /// The loudest frame of a busy region, as the reference of retrigger_db, fades at this rate:
    /// slower than a beeper's gaps bridge (6 dB over 0.3 s), faster than a struck pot rings.
    double region_decay_db_per_s = 20.0;
    double noise_floor_rise_db_per_s = 2.0;
    /// The localisation window: short, so that it holds the direct sound and as little as possible
    /// of the reflections that follow it within milliseconds (floor, counter, walls).
    double localisation_window_s = 0.010;
    double pre_onset_s = 0.004;
    /// The SNR is measured over this window from pre_onset_s before the onset.
    double snr_window_s = 0.032;
    SrpPhatLocalizer::Options srp;
  };

  /// @param start_time_s the time of the first sample pushed.
  /// @throws std::invalid_argument for fewer than two microphones or a non-positive rate.
  SoundEventDetector(const MicrophoneArray& array, double sample_rate_hz,
                     SoundClassifier classifier, Options options, double start_time_s = 0.0);
  SoundEventDetector(const MicrophoneArray& array, double sample_rate_hz,
                     SoundClassifier classifier)
      : SoundEventDetector(array, sample_rate_hz, std::move(classifier), Options{}) {}
  ~SoundEventDetector();

  /// Appends a block (one channel per microphone, at the detector's rate) and returns the events
  /// that ended in it. @throws std::invalid_argument on a channel count or rate mismatch.
  std::vector<SoundEvent> Push(const MultichannelAudio& block);
  /// Ends the stream: returns the event still open, if any.
  std::vector<SoundEvent> Flush();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// All events of a recording. @throws std::invalid_argument when the recording's channel count
/// differs from the array's microphone count (callers reading files check first and throw
/// InputError).
std::vector<SoundEvent> DetectSoundEvents(const MultichannelAudio& recording,
                                          const MicrophoneArray& array,
                                          const SoundClassifier& classifier,
                                          const SoundEventDetector::Options& options = {});

}  // namespace kitchensim::perception
