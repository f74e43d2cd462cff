#include "control/arm/look_at_controller.h"

#include <cmath>
#include <stdexcept>

namespace kitchensim::control {

LookAtController::LookAtController(const KinematicModel& model, int camera_link,
                                   LookAtOptions options)
    : model_(model),
      camera_link_(camera_link),
      chain_(model.Chain(0, camera_link)),
      options_(options) {
  if (chain_.position_indices.empty()) {
    throw std::invalid_argument("LookAtController: camera '" + model.links().at(camera_link).name +
                                "' has no moving joint between it and the base");
  }
}

double LookAtController::AngleTo(const Eigen::VectorXd& q, const Eigen::Vector3d& p_BT) const {
  const Eigen::Isometry3d X_BC = model_.FramePose(q, camera_link_);
  const Eigen::Vector3d z = X_BC.linear().col(2);
  const Eigen::Vector3d d = p_BT - X_BC.translation();
  return std::atan2(z.cross(d).norm(), z.dot(d));
}

LookAtResult LookAtController::PointAt(const Eigen::VectorXd& q,
                                       const Eigen::Vector3d& p_BT) const {
  return Solve(q, &p_BT, nullptr);
}

LookAtResult LookAtController::PointAlong(const Eigen::VectorXd& q,
                                          const Eigen::Vector3d& direction_B) const {
  if (!(direction_B.norm() > 0.0)) throw std::invalid_argument("PointAlong: zero direction");
  return Solve(q, nullptr, &direction_B);
}

LookAtResult LookAtController::Solve(const Eigen::VectorXd& q_start, const Eigen::Vector3d* p_BT,
                                     const Eigen::Vector3d* direction_B) const {
  const std::vector<int>& idx = chain_.position_indices;
  const int n = static_cast<int>(idx.size());
  LookAtResult result;
  result.q = model_.ClampToLimits(q_start);
  for (int iteration = 0;; ++iteration) {
    const std::vector<Eigen::Isometry3d> X_BL = model_.ForwardKinematics(result.q);
    const Eigen::Isometry3d& X_BC = X_BL[camera_link_];
    const Eigen::Vector3d z = X_BC.linear().col(2);
    const Eigen::Vector3d d =
        (p_BT ? Eigen::Vector3d(*p_BT - X_BC.translation()) : *direction_B).normalized();
    // the rotation vector that turns z onto d; its part about z itself does not matter
    const Eigen::Vector3d axis = z.cross(d);
    result.angle_error = std::atan2(axis.norm(), z.dot(d));
    result.iterations = iteration;
    if (result.angle_error <= options_.tolerance) {
      result.converged = true;
      return result;
    }
    if (iteration >= options_.max_iterations) return result;
    // near 180 degrees the cross product vanishes: turn about any axis perpendicular to z
    const Eigen::Vector3d rotation_axis =
        axis.norm() > 1e-9 ? Eigen::Vector3d(axis.normalized()) : X_BC.linear().col(0);
    const Eigen::Vector3d omega = result.angle_error * rotation_axis;
    // omega needs only its components perpendicular to z: rotation about z leaves the axis
    const Jacobian J = model_.FrameJacobianFromPoses(X_BL, camera_link_);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - z * z.transpose();
    Eigen::MatrixXd A(3, n);
    for (int k = 0; k < n; ++k) A.col(k) = P * J.block<3, 1>(0, idx[k]);
    const Eigen::MatrixXd H = A.transpose() * A + 1e-9 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd dq = H.ldlt().solve(A.transpose() * (P * omega));
    Eigen::VectorXd q = result.q;
    for (int k = 0; k < n; ++k) q[idx[k]] += dq[k];
    q = model_.ClampToLimits(q);
    if ((q - result.q).norm() < 1e-12) return result;  // held by the limits
    result.q = q;
  }
}

Eigen::VectorXd LookAtController::Rate(const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& goal) const {
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(model_.num_positions());
  double scale = 1.0;
  for (int i : chain_.position_indices) {
    qdot[i] = options_.rate_gain * (goal[i] - q[i]);
    const double limit = model_.velocity_limits()[i];
    if (std::abs(qdot[i]) * scale > limit) scale = limit / std::abs(qdot[i]);
  }
  return scale * qdot;
}

}  // namespace kitchensim::control
