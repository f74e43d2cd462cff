#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/arm/kinematic_model.h"

namespace kitchensim::control {

struct LookAtOptions {
  int max_iterations = 30;
  double tolerance = 1e-5;  ///< rad, angle between the optical axis and the line of sight
  /// Gain of the rate command (1/s): Rate() turns the remaining joint error into velocity.
  double rate_gain = 5.0;
};

struct LookAtResult {
  Eigen::VectorXd q;         ///< the configuration (num_positions); only the head joints change
  bool converged = false;    ///< within tolerance
  double angle_error = 0.0;  ///< rad, between the camera's +z and the line of sight at q
  int iterations = 0;
};

/// Points a camera's optical axis (+z of the camera frame C, OpenCV convention) at a point or
/// along a direction by moving the joints between the robot base B and C (on the default robot,
/// head pan and tilt). Iterative on the kinematic model, so it handles a camera mounted off the
/// joint axes (the line of sight from the camera changes as the head turns) and any head
/// geometry a URDF gives; joint limits are respected by clamping, and a target outside them
/// gives the nearest reachable view with converged = false. Targets and directions are in B:
/// the caller maps world targets with X_WB^-1.
class LookAtController {
 public:
  /// @param model must outlive the controller.
  /// @throws std::invalid_argument when no moving joint lies between the root and the camera.
  LookAtController(const KinematicModel& model, int camera_link, LookAtOptions options = {});

  /// Head configuration that makes the camera look at the point p_BT (m, in B), starting from q.
  LookAtResult PointAt(const Eigen::VectorXd& q, const Eigen::Vector3d& p_BT) const;
  /// Head configuration that makes the optical axis parallel to `direction_B` (any length > 0).
  LookAtResult PointAlong(const Eigen::VectorXd& q, const Eigen::Vector3d& direction_B) const;
  /// Joint velocities that move q toward `goal` (e.g. PointAt's q) at rate_gain, capped by the
  /// model's velocity limits with one common scale; zero off the head chain. rad/s.
  Eigen::VectorXd Rate(const Eigen::VectorXd& q, const Eigen::VectorXd& goal) const;

  /// The gain of the next Rate() calls [1/s].
  void set_rate_gain(double gain) { options_.rate_gain = gain; }

  /// The angle between the camera's optical axis at q and the direction to p_BT, rad.
  double AngleTo(const Eigen::VectorXd& q, const Eigen::Vector3d& p_BT) const;
  const KinematicChain& chain() const { return chain_; }

 private:
  LookAtResult Solve(const Eigen::VectorXd& q, const Eigen::Vector3d* p_BT,
                     const Eigen::Vector3d* direction_B) const;

  const KinematicModel& model_;
  int camera_link_;
  KinematicChain chain_;
  LookAtOptions options_;
};

}  // namespace kitchensim::control
