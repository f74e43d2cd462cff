#pragma once

#include <string>
#include <vector>

namespace kitchensim::perception {

/// Spectral and temporal features of one sound event: what tells an impact (sharp attack, one
/// exponential decay, a modal spectrum), an alarm (a tone in periodic beeps) and an unknown sound
/// (clatter: many onsets, broadband; speech-like: slow attacks, flat spectrum, syllabic rhythm)
/// apart. Computed from the frames of the event by the sound event detector.
struct SoundFeatures {
  double flatness = 1.0;    ///< spectral flatness of the event's mean power spectrum, (0, 1]
  double tonality = 0.0;    ///< share of the band's power in its strongest bin, (0, 1]
  double duration_s = 0.0;  ///< from the onset to the last frame above the activity threshold
  double attack_s = 0.0;    ///< from the onset to the loudest frame
  double decay_rate_db_per_s = 0.0;  ///< slope of a line fitted to the level after the peak
  double decay_fit_r2 = 0.0;  ///< how well that line fits, [0, 1]: 1 for an exponential decay
  /// Normalised autocorrelation of the detrended level envelope, largest over lags of 0.1-0.8 s,
  /// [-1, 1]: near 1 for periodic beeps.
  double periodicity = 0.0;
  int onset_count = 1;  ///< onsets inside the event, the first one included

  /// The classifier's inputs, in FeatureNames() order (logarithms where a feature spans decades).
  std::vector<double> AsVector() const;
  static std::vector<std::string> FeatureNames();
};

/// Computes the features from an event's frames.
/// @param level_db frame levels [dB] from the onset frame to the last active frame (>= 1 frame).
/// @param mean_power_spectrum the event's mean power spectrum over the analysis band (>= 2 bins).
/// @param hop_s time between frames; @param onset_count onsets detected inside the event.
SoundFeatures ComputeSoundFeatures(const std::vector<double>& level_db,
                                   const std::vector<double>& mean_power_spectrum, double hop_s,
                                   int onset_count);

/// The features a fixed early window after the onset supplies (the early report's classifier
/// inputs): those of SoundFeatures that do not need the whole event. Duration and periodicity do:
/// every event lasts at least the window, and a beeper's period (0.2-0.8 s) is longer than it.
/// Within the window, an impact peaks in its first frames and decays (fast for wood, plastic and
/// cardboard, by a few dB for ringing metal and glass after its broadband click); an alarm's
/// tone holds its level in one bin; clatter is flat and bursts again; speech rises slowly.
struct EarlySoundFeatures {
  double window_s = 0.0;  ///< the window the features were computed over, from the onset frame
  double flatness = 1.0;  ///< of the window's mean power spectrum, (0, 1]
  double tonality = 0.0;  ///< share of the band's power in its strongest bin, (0, 1]
  double attack_s = 0.0;  ///< from the onset frame to the window's loudest frame
  double decay_rate_db_per_s = 0.0;  ///< slope of the level after that frame, within the window
  double decay_fit_r2 = 0.0;         ///< how well a line fits that level, [0, 1]
  int onset_count = 1;               ///< onsets within the window, the first one included

  /// The early classifier's inputs, in FeatureNames() order, scaled as SoundFeatures::AsVector().
  std::vector<double> AsVector() const;
  static std::vector<std::string> FeatureNames();
};

/// Computes the early features from the frames of an event's early window (the same inputs as
/// ComputeSoundFeatures(), restricted to the window; @param window_s recorded in the result).
EarlySoundFeatures ComputeEarlySoundFeatures(const std::vector<double>& level_db,
                                             const std::vector<double>& mean_power_spectrum,
                                             double hop_s, int onset_count, double window_s);

}  // namespace kitchensim::perception
