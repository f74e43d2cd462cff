#include "control/arm/resolved_rate_controller.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kitchensim::control {

ResolvedRateController::ResolvedRateController(const KinematicModel& model, int base_link,
                                               int tip_link, ResolvedRateOptions options)
    : model_(model), chain_(model.Chain(base_link, tip_link)), options_(std::move(options)) {
  const int n = model.num_positions();
  if (chain_.position_indices.empty()) {
    throw std::invalid_argument("ResolvedRateController: no moving joint on the chain");
  }
  if (options_.posture.size() == 0) options_.posture = model.MidRangePositions();
  if (options_.velocity_limits.size() == 0) options_.velocity_limits = model.velocity_limits();
  if (options_.acceleration_limits.size() == 0) {
    options_.acceleration_limits = 5.0 * options_.velocity_limits;
  }
  if (options_.posture.size() != n || options_.velocity_limits.size() != n ||
      options_.acceleration_limits.size() != n) {
    throw std::invalid_argument("ResolvedRateController: option vectors need one entry per joint");
  }
  Reset();
}

void ResolvedRateController::Reset(const Eigen::VectorXd& qdot) {
  if (qdot.size() != model_.num_positions()) {
    throw std::invalid_argument("ResolvedRateController::Reset: wrong size");
  }
  previous_ = qdot;
}

void ResolvedRateController::ApplyLimits(const Eigen::VectorXd& q, double dt,
                                         Eigen::VectorXd& dq) const {
  const std::vector<int>& idx = chain_.position_indices;
  const int n = static_cast<int>(idx.size());
  // one common scale for each limit keeps the tip moving in the commanded direction
  double scale = 1.0;
  for (int k = 0; k < n; ++k) {
    const double limit = options_.velocity_limits[idx[k]];
    if (std::abs(dq[k]) * scale > limit) scale = limit / std::abs(dq[k]);
  }
  dq *= scale;
  Eigen::VectorXd previous(n);
  for (int k = 0; k < n; ++k) previous[k] = previous_[idx[k]];
  Eigen::VectorXd change = dq - previous;
  double change_scale = 1.0;
  for (int k = 0; k < n; ++k) {
    const double limit = options_.acceleration_limits[idx[k]] * dt;
    if (std::abs(change[k]) * change_scale > limit) change_scale = limit / std::abs(change[k]);
  }
  dq = previous + change_scale * change;
  // never step past a position limit within this tick
  const Eigen::VectorXd& lower = model_.lower_limits();
  const Eigen::VectorXd& upper = model_.upper_limits();
  for (int k = 0; k < n; ++k) {
    const int i = idx[k];
    dq[k] = std::clamp(dq[k], (lower[i] - q[i]) / dt, (upper[i] - q[i]) / dt);
  }
}

Eigen::VectorXd ResolvedRateController::Step(const Eigen::VectorXd& q,
                                             const Eigen::Isometry3d& X_AD, const Vector6d& V_AD_ff,
                                             double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("ResolvedRateController::Step: dt must be > 0");
  const std::vector<int>& idx = chain_.position_indices;
  const int n = static_cast<int>(idx.size());

  // commanded tip twist: feed-forward plus proportional pose error, capped in speed
  const std::vector<Eigen::Isometry3d> X_BL = model_.ForwardKinematics(q);
  const Eigen::Isometry3d X_AE = X_BL[chain_.base_link].inverse() * X_BL[chain_.tip_link];
  const Vector6d error = PoseError(X_AE, X_AD);
  Vector6d V = V_AD_ff;
  V.head<3>() += options_.orientation_gain * error.head<3>();
  V.tail<3>() += options_.position_gain * error.tail<3>();
  const double w = V.head<3>().norm();
  if (w > options_.max_angular_speed) V.head<3>() *= options_.max_angular_speed / w;
  const double v = V.tail<3>().norm();
  if (v > options_.max_linear_speed) V.tail<3>() *= options_.max_linear_speed / v;

  // damped least squares through the SVD, with damping only near singularities
  const Jacobian J_full = model_.RelativeJacobianFromPoses(X_BL, chain_.base_link, chain_.tip_link);
  Eigen::MatrixXd J(6, n);
  for (int k = 0; k < n; ++k) J.col(k) = J_full.col(idx[k]);
  // the damped least-squares step through the eigen decomposition of J J^T (6 x 6, fixed size):
  // its eigenvalues are the squared singular values sigma_s^2 of J, its eigenvectors the left
  // singular vectors u_s, and v_s = J^T u_s / sigma_s, so that
  //   dq = sum_s v_s sigma_s / (sigma_s^2 + lambda^2) u_s^T V = J^T sum_s u_s u_s^T V / (sigma_s^2
  //   + lambda^2)
  // with damping only near singularities
  const Eigen::Matrix<double, 6, 6> JJt = (J * J.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(JJt);
  const Vector6d sigma2 = eigen.eigenvalues().cwiseMax(0.0);  // ascending
  const Eigen::Matrix<double, 6, 6>& U = eigen.eigenvectors();
  const double sigma_min = n < 6 ? 0.0 : std::sqrt(sigma2[0]);
  const double eps = options_.singular_threshold;
  const double lambda2 = sigma_min >= eps ? 0.0
                                          : options_.max_damping * options_.max_damping *
                                                (1.0 - std::pow(sigma_min / eps, 2));
  last_damping_ = std::sqrt(lambda2);
  const Vector6d uV = U.transpose() * V;
  Vector6d weights = Vector6d::Zero();  // the step in the basis of the u_s
  for (int s = 0; s < 6; ++s) {
    const double denominator = sigma2[s] + lambda2;
    if (denominator > 1e-12) weights[s] = uV[s] / denominator;
  }
  Eigen::VectorXd dq = J.transpose() * (U * weights);

  // posture in the nullspace of the task: N = I - sum over sigma_s > 1e-6 of v_s v_s^T
  if (options_.posture_gain > 0.0) {
    Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
    for (int s = 0; s < 6; ++s) {
      if (sigma2[s] > 1e-12) M += U.col(s) * U.col(s).transpose() / sigma2[s];
    }
    Eigen::VectorXd pull(n);
    for (int k = 0; k < n; ++k)
      pull[k] = options_.posture_gain * (options_.posture[idx[k]] - q[idx[k]]);
    dq += pull - J.transpose() * (M * (J * pull));
  }

  ApplyLimits(q, dt, dq);

  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(model_.num_positions());
  for (int k = 0; k < n; ++k) qdot[idx[k]] = dq[k];
  previous_ = qdot;
  return qdot;
}

}  // namespace kitchensim::control
