#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "perception/audio/microphone_array.h"
#include "perception/audio/sound_classifier.h"
#include "perception/audio/sound_event_detector.h"
#include "sim/acoustics/sound_event_generator.h"

namespace kitchensim::sim {

/// How the detector's two reports of random events fare: the class of each stage against the
/// truth, and how long after the direct sound's arrival the early report came.
struct ReportStatistics {
  /// true component -> reported class ("impact", "alarm", "unknown" or "missed") -> count
  std::map<std::string, std::map<std::string, int>> early, final;
  /// early report's reported_s minus the arrival of the direct sound at the array [s], per event
  /// detected
  std::vector<double> early_latency_s;
  int total = 0;
  int early_correct = 0;
  int final_correct = 0;

  /// Adds a recording's reports (DetectSoundEvents with both stages): the early report whose
  /// onset matches the arrival (sim::MatchEvent) and the final report of the same event.
  void Add(const LabelledRecording& recording, const std::vector<perception::SoundEvent>& reports);
  double LatencyPercentileS(double q) const;
  /// "early 296 / 300 (98.7 %), final ... | latency median .. ms, p95 .. ms, max .. ms"
  std::string Summary() const;
  /// Both stages' confusion, per true class (impact, alarm, unknown) and per component.
  std::string ConfusionTable() const;
};

/// RenderSetRecording() 0 to `per_component` - 1 of each of `components` (default: all) from
/// `seed`, at `snr_db` (nothing: their natural noise), through the detector with `classifier`.
/// `max_event_s` shortens the recordings (the early report needs only their start).
ReportStatistics MeasureReports(const perception::SoundClassifier& classifier, int per_component,
                                std::uint64_t seed, std::optional<double> snr_db,
                                const std::vector<std::string>& components = SoundEventComponents(),
                                double max_event_s = 1.6);

/// The head array of the shipped robot (assets/robots/head_mics.yaml).
perception::MicrophoneArray HeadArray();

}  // namespace kitchensim::sim
