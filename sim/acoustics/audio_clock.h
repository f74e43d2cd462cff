#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "perception/audio/microphone_array.h"
#include "perception/audio/multichannel_audio.h"
#include "sim/acoustics/acoustic_scene.h"

namespace kitchensim::sim {

/// The audio clock of an episode: renders the microphone array's sound in fixed blocks (10 ms by
/// default) as the episode loop advances, whatever the control rate. The loop adds each impact of
/// the physics step to the scene, then calls AdvanceTo(t, X_WM) with the array's current pose and
/// hands the blocks to perception (SoundEventDetector::Push) and, on request, to a recording.
///
///   for (const auto& impact : world.TakeImpacts()) acoustics.AddImpact(impact);
///   for (auto& block : clock.AdvanceTo(t, X_WM)) { ... detector.Push(block) ... }
class AudioClock {
 public:
  /// @param block_s block length [s]; the scene's sample rate sets the samples per block.
  AudioClock(const perception::MicrophoneArray& array, double block_s = 0.01);

  /// Renders every whole block ending at or before `t_s` with the array at pose X_WM (the
  /// `head_mics` frame in the world) and returns them in time order.
  std::vector<perception::MultichannelAudio> AdvanceTo(AcousticScene& scene, double t_s,
                                                       const Eigen::Isometry3d& X_WM);

  /// Start time [s] of the next block.
  double next_block_time_s(const AcousticScene& scene) const;

 private:
  perception::MicrophoneArray array_;
  double block_s_;
  std::int64_t next_block_ = 0;
};

/// Collects blocks into one recording (for `listen` and WAV output), channel by channel so that
/// appending stays linear in the recording's length.
class AudioRecorder {
 public:
  /// @throws std::invalid_argument when a block's channel count or rate differs from the first's.
  void Append(const perception::MultichannelAudio& block);
  /// The recording so far, [channels x frames].
  perception::MultichannelAudio Recording() const;

 private:
  double sample_rate_hz_ = 0.0;
  std::vector<std::vector<float>> channels_;
};

}  // namespace kitchensim::sim
