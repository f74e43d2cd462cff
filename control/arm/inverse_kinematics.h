#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "common/random.h"
#include "control/arm/kinematic_model.h"

namespace kitchensim::control {

/// Settings of the inverse kinematics solver.
struct IkOptions {
  int max_iterations = 150;             ///< per attempt
  int max_attempts = 30;                ///< the first from the seed, the rest from random q
  double position_tolerance = 1e-5;     ///< m
  double orientation_tolerance = 1e-4;  ///< rad
  /// Metres per radian: how much an orientation error weighs against a position error. 0.3 m
  /// is about the hand's size, so a 0.01 rad error counts like a 3 mm one at the fingertips.
  double orientation_weight = 0.3;
  double min_damping = 1e-6;  ///< Levenberg-Marquardt floor, m^2
  double max_step = 0.4;      ///< largest change of one joint per iteration, rad or m
  /// Gain of the nullspace pull toward `posture` (1/iteration); 0 disables it.
  double posture_gain = 0.05;
  /// The preferred configuration (num_positions entries); empty means the joints' mid-range.
  Eigen::VectorXd posture;
  std::uint64_t seed = 1;  ///< for the restart configurations (deterministic)
};

/// What a solve achieved. `q` is the best configuration found even when not converged.
struct IkResult {
  bool converged = false;
  int iterations = 0;  ///< over all attempts
  int attempts = 0;
  Eigen::VectorXd q;
  double position_error = 0.0;     ///< m, |p_AD - p_AE|
  double orientation_error = 0.0;  ///< rad, angle of R_AD * R_AE^T
};

/// Damped-least-squares inverse kinematics for the chain from frame A (base) to frame E (tip).
///
/// Each iteration is a Levenberg-Marquardt step on the weighted pose error with damping
/// E + min_damping, where E is half the weighted squared error (Sugihara 2011), so steps are
/// Gauss-Newton near the solution and short and safe far from it or near singularities. Joint
/// limits are an active set: a joint whose step would cross its limit is moved onto the limit and
/// the step is solved again for the others, so every iterate is inside the limits. A nullspace
/// term pulls redundant joints toward the posture without disturbing the pose to first order.
/// When an attempt stalls, the solver restarts from a random in-limit configuration drawn from a
/// stream seeded by `options.seed`: results depend only on the inputs.
class InverseKinematics {
 public:
  /// @param model must outlive this solver.
  /// @throws std::invalid_argument when the chain has no moving joint or `posture` has the wrong
  ///         size.
  InverseKinematics(const KinematicModel& model, int base_link, int tip_link,
                    IkOptions options = {});

  /// Solves for q with X_AE(q) = X_AE_desired. Joints off the chain keep their `q_seed` values.
  /// @param X_AE_desired the tip's desired pose in the base frame A.
  /// @param q_seed num_positions entries; clamped into the limits first.
  IkResult Solve(const Eigen::Isometry3d& X_AE_desired, const Eigen::VectorXd& q_seed) const;

  /// Solve() from each of `seeds` for one pose: the same results, bit for bit, for less work.
  /// The restarts after a seed's own attempt draw every chain joint from the same stream and the
  /// pose depends on the chain alone, so they are run once for all seeds whose own attempt fails.
  std::vector<IkResult> SolveEach(const Eigen::Isometry3d& X_AE_desired,
                                  const std::vector<Eigen::VectorXd>& seeds) const;

  const KinematicChain& chain() const { return chain_; }

 private:
  template <class Stop>
  bool RunAttempt(const Eigen::Isometry3d& X_AD, Eigen::VectorXd& q, int* iterations,
                  Stop stop) const;
  void DrawRestart(RandomStream& random, Eigen::VectorXd& q) const;
  bool Converged(double position, double orientation) const;

  const KinematicModel& model_;
  KinematicChain chain_;
  IkOptions options_;
};

}  // namespace kitchensim::control
