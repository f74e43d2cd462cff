#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace kitchensim::control {

/// How measurements of the target are fused (a skill file's parameters, see TargetEstimate).
struct TargetFusion {
  /// The object may creep at this speed between measurements: the estimate's variance grows by
  /// (drift_mps * dt)^2 per axis over dt [m/s].
  double drift_mps = 0.0005;
  /// A measurement farther from the estimate than this many sigmas of their combined spread is
  /// inconsistent with it.
  double gate_sigma = 4.0;
  /// The object moved when this many inconsistent measurements come in a row, or one that is at
  /// least as precise as the estimate: the estimate restarts from the newest. A single wild
  /// measurement of a coarse camera (the palm camera's first sight of the can from 0.5 m, 7 cm
  /// off) is ignored.
  int restart_count = 3;
};

/// The task's estimate of the target object's position (per-episode state): the fresh
/// measurements of every camera a skill closes its loop with, fused by their spread, an
/// inverse-variance (Kalman) filter for a static point with a random-walk drift and a
/// consistency gate. A precise fix (the palm camera near the object) then outlasts a switch to a
/// coarser camera (the head stereo camera with the hand in its view), while measurements that
/// only a moved object explains replace the estimate (TargetFusion::restart_count). Isotropic: one
/// variance for the three axes, as the quality monitor's noise feature is one spread.
class TargetEstimate {
 public:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  /// Where the target is, NaN while unknown [m, world].
  const Eigen::Vector3d& p_W() const { return p_W_; }
  /// The estimate's variance per axis [m^2]; infinite for a prior that any measurement replaces.
  double variance_m2() const { return variance_m2_; }

  /// A position known otherwise (a touch, a search's finding; NaN for a new, unknown object): a
  /// prior of infinite variance, which the next measurement replaces.
  void Reset(const Eigen::Vector3d& p_W);
  /// Fuse camera `camera`'s measurement p_WO, taken at time_s with 1-sigma spread sigma_m per
  /// axis. A measurement not newer than the camera's last fused one is skipped (a camera frame
  /// is read on every control tick until the next arrives). Returns whether it was fused.
  bool Fuse(int camera, const Eigen::Vector3d& p_WO, double sigma_m, double time_s,
            const TargetFusion& fusion);

 private:
  Eigen::Vector3d p_W_ = Eigen::Vector3d::Constant(kNaN);
  double variance_m2_ = std::numeric_limits<double>::infinity();
  double time_s_ = -std::numeric_limits<double>::infinity();
  std::vector<double> fused_s_;  ///< per camera: the newest fused measurement's time [s]
  int inconsistent_ = 0;         ///< inconsistent measurements in a row
};

}  // namespace kitchensim::control
