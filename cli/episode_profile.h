#pragma once

#include <chrono>

namespace kitchensim::cli {

/// Where an episode's wall time goes, stage by stage (DESIGN.md "One control tick"), for the
/// episode benchmark. Clock readings never reach an episode's outputs, which stay deterministic.
struct EpisodeProfile {
  double physics_s = 0.0;     ///< world steps with their disturbances and contact events
  double render_s = 0.0;      ///< camera frames (Embree) and their sensor model
  double perception_s = 0.0;  ///< stereo and palm localisation, quality monitors
  double acoustics_s = 0.0;   ///< impact synthesis, propagation, sound events
  double decision_s = 0.0;    ///< the task executive: eqs. (5)-(8), the net, the arm control
  double total_s = 0.0;       ///< the whole episode, recorders and setup included
  long physics_steps = 0;
  long camera_rays = 0;  ///< primary rays of every frame rendered (one per pixel)
};

/// Adds the wall time of its scope to `*seconds`; does nothing when `seconds` is null.
class StageTimer {
 public:
  explicit StageTimer(double* seconds)
      : seconds_(seconds),
        start_(seconds ? std::chrono::steady_clock::now() : Clock::time_point()) {}
  ~StageTimer() {
    if (seconds_) *seconds_ += std::chrono::duration<double>(Clock::now() - start_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  double* seconds_;
  Clock::time_point start_;
};

}  // namespace kitchensim::cli
