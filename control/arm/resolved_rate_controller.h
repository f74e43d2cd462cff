#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/arm/kinematic_model.h"

namespace kitchensim::control {

/// Gains and limits of the Cartesian resolved-rate controller.
struct ResolvedRateOptions {
  double position_gain = 4.0;      ///< 1/s: the error's time constant is 1/gain
  double orientation_gain = 4.0;   ///< 1/s
  double max_linear_speed = 0.5;   ///< m/s, cap on the commanded tip speed
  double max_angular_speed = 1.5;  ///< rad/s
  /// Damping grows from 0 as the smallest singular value of the Jacobian falls below
  /// `singular_threshold`, up to `max_damping` at a singularity (Nakamura and Hanafusa's
  /// variable damping): exact tracking away from singularities, bounded joint speeds at them.
  double singular_threshold = 0.04;  ///< m/rad (singular values of the Jacobian)
  double max_damping = 0.04;         ///< m/rad
  /// Gain of the nullspace pull toward `posture` (1/s); 0 disables it.
  double posture_gain = 0.5;
  Eigen::VectorXd posture;              ///< num_positions entries; empty: mid-range
  Eigen::VectorXd velocity_limits;      ///< per q entry, rad/s or m/s; empty: the URDF's
  Eigen::VectorXd acceleration_limits;  ///< per q entry, rad/s^2 or m/s^2; empty: 5 x velocity
};

/// Cartesian resolved-rate control of a tip frame E relative to a base frame A: each tick maps
/// the pose error plus a feed-forward twist to joint velocities of the chain from A to E.
///
///   V = V_ff + K (pose error),  qdot = J^T (J J^T + lambda^2 I)^-1 V + N k (q_posture - q)
///
/// then scaled as a whole (so the tip keeps its direction) into the joint velocity limits, the
/// acceleration limits relative to the previous command, and the position limits within one
/// tick. Holds the previous command (per-episode state); the model is shared read-only.
class ResolvedRateController {
 public:
  /// @param model must outlive the controller.
  /// @throws std::invalid_argument when the chain has no moving joint or an option vector has
  ///         the wrong size.
  ResolvedRateController(const KinematicModel& model, int base_link, int tip_link,
                         ResolvedRateOptions options = {});

  /// Forgets the previous command (the robot is at rest, or moving with `qdot`).
  void Reset(const Eigen::VectorXd& qdot);
  void Reset() { Reset(Eigen::VectorXd::Zero(model_.num_positions())); }

  /// One control tick.
  /// @param q the measured configuration (num_positions).
  /// @param X_AD the desired tip pose in A.
  /// @param V_AD_ff the desired tip twist [w; v] in A (rad/s, m/s), zero for a set-point.
  /// @param dt the control period, s (> 0).
  /// @return joint velocities (num_positions; zero off the chain), rad/s or m/s.
  Eigen::VectorXd Step(const Eigen::VectorXd& q, const Eigen::Isometry3d& X_AD,
                       const Vector6d& V_AD_ff, double dt);

  /// The gains of the next Steps (a skill's own) [1/s].
  void set_gains(double position_gain, double orientation_gain) {
    options_.position_gain = position_gain;
    options_.orientation_gain = orientation_gain;
  }

  /// The damping used in the last Step, m/rad (0 away from singularities).
  double last_damping() const { return last_damping_; }
  const KinematicChain& chain() const { return chain_; }

 private:
  /// The chain's step dq within the joints' velocity limits (one common scale, so that the tip
  /// keeps the commanded direction), their acceleration limits from the last step, and short of
  /// their position limits within dt.
  void ApplyLimits(const Eigen::VectorXd& q, double dt, Eigen::VectorXd& dq) const;
  const KinematicModel& model_;
  KinematicChain chain_;
  ResolvedRateOptions options_;
  Eigen::VectorXd previous_;
  double last_damping_ = 0.0;
};

}  // namespace kitchensim::control
