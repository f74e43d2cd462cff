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
///
/// A measurement's error has a random part, new in every frame, and a systematic part (what a
/// camera's calibration leaves), the same in every frame of that camera: averaging one camera's
/// frames shrinks the first and not the second. The estimate keeps its systematic share apart
/// and treats that of consecutive measurements of one camera as one error (fully correlated: it
/// cancels in their difference, and the gain weighs the random shares alone), that of different
/// cameras as independent errors. A camera's frames after another camera's count as independent
/// of its earlier ones: an approximation that can only understate what they have in common.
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
  /// Fuse camera `camera`'s measurement p_WO, taken at time_s with 1-sigma errors per axis
  /// sigma_m (random, > 0) and systematic_m (>= 0). A measurement not newer than the camera's
  /// last fused one is skipped (a camera frame is read on every control tick until the next
  /// arrives). Returns whether it was fused.
  bool Fuse(int camera, const Eigen::Vector3d& p_WO, double sigma_m, double systematic_m,
            double time_s, const TargetFusion& fusion);
  /// The systematic share of variance_m2() [m^2].
  double systematic_m2() const { return systematic_m2_; }

 private:
  Eigen::Vector3d p_W_ = Eigen::Vector3d::Constant(kNaN);
  double variance_m2_ = std::numeric_limits<double>::infinity();
  double systematic_m2_ = 0.0;
  int last_camera_ = -1;  ///< the camera of the newest fused measurement
  double time_s_ = -std::numeric_limits<double>::infinity();
  std::vector<double> fused_s_;  ///< per camera: the newest fused measurement's time [s]
  int inconsistent_ = 0;         ///< inconsistent measurements in a row
};

}  // namespace kitchensim::control
