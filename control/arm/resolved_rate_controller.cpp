#include "control/arm/resolved_rate_controller.h"

#include <Eigen/SVD>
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

Eigen::VectorXd ResolvedRateController::Step(const Eigen::VectorXd& q,
                                             const Eigen::Isometry3d& X_AD, const Vector6d& V_AD_ff,
                                             double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("ResolvedRateController::Step: dt must be > 0");
  const std::vector<int>& idx = chain_.position_indices;
  const int n = static_cast<int>(idx.size());

  // commanded tip twist: feed-forward plus proportional pose error, capped in speed
  const Vector6d error = PoseError(model_.RelativePose(q, chain_.base_link, chain_.tip_link), X_AD);
  Vector6d V = V_AD_ff;
  V.head<3>() += options_.orientation_gain * error.head<3>();
  V.tail<3>() += options_.position_gain * error.tail<3>();
  const double w = V.head<3>().norm();
  if (w > options_.max_angular_speed) V.head<3>() *= options_.max_angular_speed / w;
  const double v = V.tail<3>().norm();
  if (v > options_.max_linear_speed) V.tail<3>() *= options_.max_linear_speed / v;

  // damped least squares through the SVD, with damping only near singularities
  const Jacobian J_full = model_.RelativeJacobian(q, chain_.base_link, chain_.tip_link);
  Eigen::MatrixXd J(6, n);
  for (int k = 0; k < n; ++k) J.col(k) = J_full.col(idx[k]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const int rank = static_cast<int>(sigma.size());
  const double sigma_min = rank < 6 ? 0.0 : sigma[rank - 1];
  const double eps = options_.singular_threshold;
  const double lambda2 = sigma_min >= eps ? 0.0
                                          : options_.max_damping * options_.max_damping *
                                                (1.0 - std::pow(sigma_min / eps, 2));
  last_damping_ = std::sqrt(lambda2);
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd uV = svd.matrixU().transpose() * V;
  for (int s = 0; s < rank; ++s) {
    const double denominator = sigma[s] * sigma[s] + lambda2;
    if (denominator > 1e-12) dq += svd.matrixV().col(s) * (sigma[s] / denominator * uV[s]);
  }

  // posture in the nullspace of the task
  if (options_.posture_gain > 0.0) {
    Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
    for (int s = 0; s < rank; ++s) {
      if (sigma[s] > 1e-6) N -= svd.matrixV().col(s) * svd.matrixV().col(s).transpose();
    }
    Eigen::VectorXd pull(n);
    for (int k = 0; k < n; ++k)
      pull[k] = options_.posture_gain * (options_.posture[idx[k]] - q[idx[k]]);
    dq += N * pull;
  }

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

  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(model_.num_positions());
  for (int k = 0; k < n; ++k) qdot[idx[k]] = dq[k];
  previous_ = qdot;
  return qdot;
}

}  // namespace kitchensim::control
