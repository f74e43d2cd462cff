#include "control/arm/inverse_kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/random.h"

namespace kitchensim::control {
namespace {

struct Errors {
  Vector6d weighted;  // [w * rotation vector; position]
  double position = 0.0;
  double orientation = 0.0;
  double cost = 0.0;  // half the weighted squared error, m^2
};

Errors Evaluate(const Eigen::Isometry3d& X_AE, const Eigen::Isometry3d& X_AD, double weight) {
  Errors e;
  const Vector6d error = PoseError(X_AE, X_AD);
  e.orientation = error.head<3>().norm();
  e.position = error.tail<3>().norm();
  e.weighted.head<3>() = weight * error.head<3>();
  e.weighted.tail<3>() = error.tail<3>();
  e.cost = 0.5 * e.weighted.squaredNorm();
  return e;
}

}  // namespace

InverseKinematics::InverseKinematics(const KinematicModel& model, int base_link, int tip_link,
                                     IkOptions options)
    : model_(model), chain_(model.Chain(base_link, tip_link)), options_(std::move(options)) {
  if (chain_.position_indices.empty()) {
    throw std::invalid_argument("InverseKinematics: no moving joint between '" +
                                model.links().at(base_link).name + "' and '" +
                                model.links().at(tip_link).name + "'");
  }
  if (options_.posture.size() == 0) options_.posture = model.MidRangePositions();
  if (options_.posture.size() != model.num_positions()) {
    throw std::invalid_argument("InverseKinematics: posture has the wrong size");
  }
}

// One attempt from q: iterates until an iterate satisfies `stop` (it sees every iterate's
// errors with q as evaluated), the attempt stalls, or it runs out of iterations. Counts the
// steps taken in *iterations. Returns true when `stop` ended it.
template <class Stop>
bool InverseKinematics::RunAttempt(const Eigen::Isometry3d& X_AD, Eigen::VectorXd& q,
                                   int* iterations, Stop stop) const {
  const std::vector<int>& idx = chain_.position_indices;
  const int n = static_cast<int>(idx.size());
  const double w = options_.orientation_weight;
  const Eigen::VectorXd& lower = model_.lower_limits();
  const Eigen::VectorXd& upper = model_.upper_limits();
  double attempt_best = std::numeric_limits<double>::infinity();
  int since_progress = 0;
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    const Errors e = Evaluate(model_.RelativePose(q, chain_.base_link, chain_.tip_link), X_AD, w);
    if (stop(e.cost, e.position, e.orientation, q)) return true;
    // an attempt that has stopped improving is stuck in a local minimum or on a limit
    if (e.cost < 0.99 * attempt_best) {
      attempt_best = e.cost;
      since_progress = 0;
    } else if (++since_progress > 15) {
      break;
    }
    ++*iterations;

    const Jacobian J_full = model_.RelativeJacobian(q, chain_.base_link, chain_.tip_link);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
    for (int k = 0; k < n; ++k) J.col(k) = J_full.col(idx[k]);
    J.topRows<3>() *= w;

    // active set: joints that would cross a limit are put onto it, the rest re-solved
    const double damping = e.cost + options_.min_damping;
    std::vector<bool> locked(n, false);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
    for (int pass = 0; pass <= n; ++pass) {
      Vector6d residual = e.weighted;
      Eigen::Matrix<double, 6, Eigen::Dynamic> J_free = J;
      for (int k = 0; k < n; ++k) {
        if (!locked[k]) continue;
        residual -= J.col(k) * dq[k];
        J_free.col(k).setZero();
      }
      Eigen::MatrixXd H = J_free.transpose() * J_free;
      H.diagonal().array() += damping;
      const Eigen::VectorXd step = H.ldlt().solve(J_free.transpose() * residual);
      bool new_lock = false;
      for (int k = 0; k < n; ++k) {
        if (locked[k]) continue;
        dq[k] = step[k];
        const int i = idx[k];
        if (q[i] + dq[k] > upper[i]) {
          dq[k] = upper[i] - q[i];
          locked[k] = new_lock = true;
        } else if (q[i] + dq[k] < lower[i]) {
          dq[k] = lower[i] - q[i];
          locked[k] = new_lock = true;
        }
      }
      if (!new_lock) break;
    }

    // posture in the nullspace of the free joints' Jacobian
    if (options_.posture_gain > 0.0) {
      Eigen::Matrix<double, 6, Eigen::Dynamic> J_free = J;
      for (int k = 0; k < n; ++k) {
        if (locked[k]) J_free.col(k).setZero();
      }
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_free, Eigen::ComputeFullV);
      Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
      const auto& sigma = svd.singularValues();
      for (int s = 0; s < sigma.size(); ++s) {
        if (sigma[s] > 1e-6) N -= svd.matrixV().col(s) * svd.matrixV().col(s).transpose();
      }
      Eigen::VectorXd pull(n);
      for (int k = 0; k < n; ++k) {
        pull[k] = locked[k] ? 0.0 : options_.posture_gain * (options_.posture[idx[k]] - q[idx[k]]);
      }
      dq += N * pull;
    }

    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options_.max_step) dq *= options_.max_step / largest;
    for (int k = 0; k < n; ++k) q[idx[k]] += dq[k];
    q = model_.ClampToLimits(q);
  }
  return false;
}

void InverseKinematics::DrawRestart(RandomStream& random, Eigen::VectorXd& q) const {
  const Eigen::VectorXd& lower = model_.lower_limits();
  const Eigen::VectorXd& upper = model_.upper_limits();
  for (int i : chain_.position_indices) {
    const bool bounded = std::isfinite(lower[i]) && std::isfinite(upper[i]);
    q[i] = bounded ? random.Uniform(lower[i], upper[i])
                   : random.Uniform(-std::numbers::pi, std::numbers::pi);
  }
}

bool InverseKinematics::Converged(double position, double orientation) const {
  return position <= options_.position_tolerance && orientation <= options_.orientation_tolerance;
}

IkResult InverseKinematics::Solve(const Eigen::Isometry3d& X_AD,
                                  const Eigen::VectorXd& q_seed) const {
  RandomStream random(DeriveSeed(options_.seed, "ik_restart"));
  IkResult best;
  best.q = model_.ClampToLimits(q_seed);
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::VectorXd q = best.q;
  // every iterate: the best so far is kept; a converged one ends the solve
  const auto keep = [&](double cost, double position, double orientation,
                        const Eigen::VectorXd& q_now) {
    if (cost < best_cost) {
      best_cost = cost;
      best.q = q_now;
      best.position_error = position;
      best.orientation_error = orientation;
    }
    if (!Converged(position, orientation)) return false;
    best.converged = true;
    return true;
  };
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    if (attempt > 0) DrawRestart(random, q);
    ++best.attempts;
    if (RunAttempt(X_AD, q, &best.iterations, keep)) return best;
  }
  return best;
}

std::vector<IkResult> InverseKinematics::SolveEach(
    const Eigen::Isometry3d& X_AD, const std::vector<Eigen::VectorXd>& seeds) const {
  // the restarts redraw every chain joint from one stream and the pose depends on the chain
  // only, so the restarts' iterates are the same for every seed: they run once, keeping each
  // new lowest cost, and a seed whose own attempt fails takes the lowest one that beats its own
  // best, exactly as Solve() would have
  struct Record {
    double cost, position, orientation;
    Eigen::VectorXd q;
  };
  std::vector<Record> records;
  bool restarts_run = false, restarts_converged = false;
  int restart_iterations = 0, restart_attempts = 0;
  const auto run_restarts = [&](const Eigen::VectorXd& q_any) {
    RandomStream random(DeriveSeed(options_.seed, "ik_restart"));
    Eigen::VectorXd q = q_any;
    double lowest = std::numeric_limits<double>::infinity();
    const auto keep = [&](double cost, double position, double orientation,
                          const Eigen::VectorXd& q_now) {
      if (cost < lowest) {
        lowest = cost;
        records.push_back({cost, position, orientation, q_now});
      }
      return Converged(position, orientation);
    };
    for (int attempt = 1; attempt < options_.max_attempts; ++attempt) {
      DrawRestart(random, q);
      ++restart_attempts;
      if (RunAttempt(X_AD, q, &restart_iterations, keep)) {
        restarts_converged = true;
        break;
      }
    }
    restarts_run = true;
  };
  std::vector<IkResult> results;
  for (const Eigen::VectorXd& q_seed : seeds) {
    IkResult best;
    best.q = model_.ClampToLimits(q_seed);
    double best_cost = std::numeric_limits<double>::infinity();
    Eigen::VectorXd q = best.q;
    ++best.attempts;
    const bool done = RunAttempt(
        X_AD, q, &best.iterations,
        [&](double cost, double position, double orientation, const Eigen::VectorXd& q_now) {
          if (cost < best_cost) {
            best_cost = cost;
            best.q = q_now;
            best.position_error = position;
            best.orientation_error = orientation;
          }
          return Converged(position, orientation);
        });
    if (done) {
      best.converged = true;
    } else if (options_.max_attempts > 1) {
      if (!restarts_run) run_restarts(q);
      best.attempts += restart_attempts;
      best.iterations += restart_iterations;
      best.converged = restarts_converged;
      if (!records.empty() && records.back().cost < best_cost) {
        const Record& r = records.back();
        for (int i : chain_.position_indices) best.q[i] = r.q[i];
        best.position_error = r.position;
        best.orientation_error = r.orientation;
      }
    }
    results.push_back(std::move(best));
  }
  return results;
}

}  // namespace kitchensim::control
