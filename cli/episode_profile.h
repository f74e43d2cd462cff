#pragma once

#include <time.h>

namespace kitchensim::cli {

/// The process's CPU time [s]: the episode benchmark's clock, so that other load on a shared
/// machine does not count against the episode (an episode runs on one thread).
inline double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Where an episode's CPU time goes, stage by stage (DESIGN.md "One control tick"), for the
/// episode benchmark. Clock readings never reach an episode's outputs, which stay deterministic.
struct EpisodeProfile {
  double physics_s = 0.0;  ///< world steps with their disturbances and contact events
  /// camera frames (Embree) and their sensor model, those rendered on demand while perceiving
  /// (a window's rest, a right image's bands) included
  double render_s = 0.0;
  double perception_s = 0.0;  ///< stereo and palm localisation, quality monitors
  double acoustics_s = 0.0;   ///< impact synthesis, propagation, sound events
  /// the task executive but its controllers: beliefs, eqs. (5)-(8) with the fuzzy rule bases,
  /// the net, the decision unit
  double decision_s = 0.0;
  double motion_s = 0.0;  ///< the arm and head controllers (TaskExecutive::ProfileMotion)
  double setup_s = 0.0;   ///< the episode's construction: world, robot, start posture, task
  double total_s = 0.0;   ///< the whole episode, recorders and setup included
  long physics_steps = 0;
  long camera_rays = 0;       ///< primary rays of every frame rendered (one per pixel)
  long shadow_rays = 0;       ///< their shadow rays (one per lit pixel and light it faces)
  long window_frames = 0;     ///< frames perceived through their windows alone
  long window_fallbacks = 0;  ///< frames whose window needed the rest of the image
  /// Camera rays cast in the ticks whose frames a search after a sound asked for (the head
  /// looked along the sound's direction and the object could be anywhere: the executive's
  /// expectation had an infinite radius), fallbacks included.
  long search_rays = 0;
  long cone_windows = 0;  ///< windows requested of searching cameras from that cone
  /// whole left stereo frames whose right image was rendered in bands or not at all
  long partial_rights = 0;
};

/// Adds the CPU time of its scope to `*seconds`; does nothing when `seconds` is null.
class StageTimer {
 public:
  explicit StageTimer(double* seconds)
      : seconds_(seconds), start_(seconds ? ProcessCpuSeconds() : 0.0) {}
  ~StageTimer() {
    if (seconds_) *seconds_ += ProcessCpuSeconds() - start_;
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double* seconds_;
  double start_;
};

}  // namespace kitchensim::cli
