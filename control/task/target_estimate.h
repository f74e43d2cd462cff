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
/// measurements of every camera a skill closes its loop with, fused by their spread, for a static
/// point with a random-walk drift and a consistency gate. A precise fix (the palm camera near the
/// object) then outlasts a switch to a coarser camera (the head stereo camera with the hand in
/// its view), while measurements that only a moved object explains replace the estimate
/// (TargetFusion::restart_count). Isotropic: one variance for the three axes, as the quality
/// monitor's noise feature is one spread.
///
/// A measurement's error has a random part n, new in every frame, and a systematic part (what a
/// camera's calibration leaves), the same draw in every frame of that camera scaled by the
/// frame's geometry: camera c's measurement i is z_i = p + s_i u_c + n_i, with s_i its
/// systematic 1-sigma at that range and u_c the camera's standard-normal draw. The estimate is a
/// weighted mean of the measurements, p^ = sum w_i z_i (sum w_i = 1), whose error variance is
///
///     V = sum_c A_c^2 + R,   A_c = sum_{i of c} w_i s_i,   R = sum_i w_i^2 var(n_i),
///
/// and each new measurement gets the weight k that minimises the new V. A camera's frames then
/// count together as one measurement of its systematic error however many there are, another
/// camera's as an independent one, and a camera's frames after another camera's still share its
/// draw: the head camera taking over from the palm camera near the object moves the estimate by
/// a few percent of its bias, not by the whole of it. The draws themselves are not estimated
/// (a bias learnt by comparing cameras would move the estimate whenever a camera's error changes
/// for another reason, a hand entering its view).
class TargetEstimate {
 public:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  /// Where the target is, NaN while unknown [m, world]: the measurements' estimate moved by
  /// what touch has felt (Shift).
  Eigen::Vector3d p_W() const { return p_W_ + felt_W_; }
  /// The estimate's variance per axis, V [m^2]; infinite for a prior that any measurement
  /// replaces.
  double variance_m2() const;
  /// The systematic share of variance_m2(), sum_c A_c^2 [m^2].
  double systematic_m2() const;

  /// A position known otherwise (a touch, a search's finding; NaN for a new, unknown object): a
  /// prior of infinite variance, which the next measurement replaces.
  void Reset(const Eigen::Vector3d& p_W);
  /// Fuse camera `camera`'s measurement p_WO, taken at time_s with 1-sigma errors per axis
  /// sigma_m (random, > 0) and systematic_m (>= 0). A measurement not newer than the camera's
  /// last fused one is skipped (a camera frame is read on every control tick until the next
  /// arrives). Returns whether it was fused.
  bool Fuse(int camera, const Eigen::Vector3d& p_WO, double sigma_m, double systematic_m,
            double time_s, const TargetFusion& fusion);
  /// Touch found the target off (an open finger that landed on it): p_W() moves by d_W. The
  /// measurements go on being fused and gated as they come, since the shift corrects the error
  /// they share; it ends when the estimate restarts or is reset.
  void Shift(const Eigen::Vector3d& d_W) { felt_W_ += d_W; }

 private:
  /// Replace the estimate by camera `camera`'s measurement (errors: r random variance, s
  /// systematic 1-sigma): the object moved, or nothing was known.
  void Restart(int camera, const Eigen::Vector3d& p_WO, double r, double s);

  Eigen::Vector3d p_W_ = Eigen::Vector3d::Constant(kNaN);  ///< the measurements' estimate
  Eigen::Vector3d felt_W_ = Eigen::Vector3d::Zero();       ///< touch's correction of it
  bool known_ = false;                                     ///< whether p_W_ comes from measurements
  double random_m2_ = 0.0;  ///< R: the random share of the variance, the drift's included [m^2]
  std::vector<double> systematic_m_;  ///< A_c per camera [m]
  double time_s_ = -std::numeric_limits<double>::infinity();
  std::vector<double> fused_s_;  ///< per camera: the newest fused measurement's time [s]
  int inconsistent_ = 0;         ///< inconsistent measurements in a row
};

}  // namespace kitchensim::control
