#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "perception/audio/microphone_array.h"
#include "perception/audio/multichannel_audio.h"
#include "perception/audio/sound_classifier.h"
#include "perception/audio/sound_features.h"
#include "perception/audio/srp_phat.h"

namespace kitchensim::perception {

/// Which report of an event a SoundEvent is: the detector reports every event twice, with one id.
enum class SoundEventStage {
  /// As soon as the early window after the onset (SoundClassifier::Early::window_s) has been
  /// heard: onset, direction, snr_db, peak_sharpness and the early classifier's class.
  kEarly,
  /// When the event has ended: the same onset, direction and quality features, with the
  /// whole-event class, duration and features.
  kFinal,
};
std::string_view SoundEventStageName(SoundEventStage stage);  ///< "early", "final"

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
  /// The event's number in its detector's stream, 1, 2, ... in onset order: an early and a final
  /// report with the same id are one sound (the final refines the early), another id is another.
  std::int64_t id = 0;
  SoundEventStage stage = SoundEventStage::kFinal;
  double time_s = 0.0;  ///< onset time in the recording's (or episode's) clock [s]
  /// The end of the audio the detector had been given when it made this report [s], in the same
  /// clock: the report is available from then (the end of the 10 ms block it came with).
  double reported_s = 0.0;
  /// Final: until the level fell back to the noise (capped by max_event_s). Early: the early
  /// window (the event goes on).
  double duration_s = 0.0;
  DirectionEstimate direction;  ///< azimuth and elevation in the array frame M
  /// Trust in the direction, in [0, 1]: peak_sharpness times a logistic of snr_db (0.5 at 5 dB,
  /// 2 dB wide): a sharp peak means little when the event is buried in noise.
  double direction_confidence = 0.0;
  /// Early: the early classifier's, from early_features; final: the whole-event classifier's.
  SoundClassification classification;
  double snr_db = 0.0;
  double peak_sharpness = 0.0;
  SoundFeatures features;  ///< of the whole event; final reports only (default in early ones)
  EarlySoundFeatures early_features;  ///< of the early window, in both reports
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
/// onset (the direct sound precedes its reflections).
///
/// Every event is reported twice, with one id, early report first:
/// - early (SoundEventStage::kEarly), in the Push() whose block completes the early window: the
///   event's frames that end within the classifier's early window_s after the onset, once the
///   direction is in (localisation and SNR need the 32 ms from 4 ms before the onset). Its class
///   is the early classifier's on those frames (EarlySoundFeatures). With 16 ms frames every
///   8 ms and 10 ms blocks, the report comes between window_s - 8 ms and window_s + 10 ms after
///   the detected onset (for windows of at least the 28 ms the direction needs).
/// - final (SoundEventStage::kFinal), when the event ends: the class from the features of the
///   whole event, and everything else as in the early report.
/// An event that ends before its early window is complete (a louder sound ends it, or the
/// stream does: Flush()) gives both reports at once, the early one first, classified from the
/// frames it had.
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
  /// @throws std::invalid_argument for fewer than two microphones, a non-positive rate, or a
  ///         classifier without components in either stage or without an early window.
  SoundEventDetector(const MicrophoneArray& array, double sample_rate_hz,
                     SoundClassifier classifier, Options options, double start_time_s = 0.0);
  SoundEventDetector(const MicrophoneArray& array, double sample_rate_hz,
                     SoundClassifier classifier)
      : SoundEventDetector(array, sample_rate_hz, std::move(classifier), Options{}) {}
  ~SoundEventDetector();

  /// Appends a block (one channel per microphone, at the detector's rate) and returns the reports
  /// it completed, in the order they were made (an event's early report before its final one).
  /// @throws std::invalid_argument on a channel count or rate mismatch.
  std::vector<SoundEvent> Push(const MultichannelAudio& block);
  /// Ends the stream: returns the reports of the event still open, if any.
  std::vector<SoundEvent> Flush();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Which reports DetectSoundEvents() returns.
enum class SoundEventReports {
  kFinal,          ///< one per event, when it has ended
  kEarlyAndFinal,  ///< both, in the order the detector made them
};

/// Keeps the reports `which` asks for (removes the early ones for kFinal), in order.
void SelectReports(std::vector<SoundEvent>& reports, SoundEventReports which);

/// All events of a recording, pushed in 10 ms blocks as an episode does. @throws
/// std::invalid_argument when the recording's channel count differs from the array's microphone
/// count (callers reading files check first and throw InputError).
std::vector<SoundEvent> DetectSoundEvents(const MultichannelAudio& recording,
                                          const MicrophoneArray& array,
                                          const SoundClassifier& classifier,
                                          const SoundEventDetector::Options& options = {},
                                          SoundEventReports reports = SoundEventReports::kFinal);

}  // namespace kitchensim::perception
