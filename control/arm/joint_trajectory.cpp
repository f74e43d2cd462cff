#include "control/arm/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kitchensim::control {
namespace {

// Peak rates of s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 over duration T: ds/dt = 15/8 / T,
// d2s/dt2 = 10 / sqrt(3) / T^2.
constexpr double kQuinticPeakVelocity = 15.0 / 8.0;
const double kQuinticPeakAcceleration = 10.0 / std::sqrt(3.0);

}  // namespace

JointTrajectory::JointTrajectory(std::vector<Eigen::VectorXd> waypoints,
                                 const Eigen::VectorXd& velocity_limits,
                                 const Eigen::VectorXd& acceleration_limits, TimeProfile profile)
    : waypoints_(std::move(waypoints)), profile_(profile) {
  if (waypoints_.empty()) throw std::invalid_argument("JointTrajectory: no waypoints");
  const Eigen::Index n = waypoints_.front().size();
  if (velocity_limits.size() != n || acceleration_limits.size() != n) {
    throw std::invalid_argument("JointTrajectory: limits need one entry per joint");
  }
  if (!(velocity_limits.array() > 0).all() || !(acceleration_limits.array() > 0).all()) {
    throw std::invalid_argument("JointTrajectory: limits must be positive");
  }
  double end = 0.0;
  for (std::size_t k = 1; k < waypoints_.size(); ++k) {
    if (waypoints_[k].size() != n)
      throw std::invalid_argument("JointTrajectory: waypoint sizes differ");
    const Eigen::VectorXd D = (waypoints_[k] - waypoints_[k - 1]).cwiseAbs();
    // the tightest joint sets the rate of s
    double s_velocity = std::numeric_limits<double>::infinity();
    double s_accel = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (D[i] <= 0.0) continue;
      s_velocity = std::min(s_velocity, velocity_limits[i] / D[i]);
      s_accel = std::min(s_accel, acceleration_limits[i] / D[i]);
    }
    Segment segment;
    if (std::isfinite(s_velocity)) {
      if (profile_ == TimeProfile::kQuintic) {
        segment.duration = std::max(kQuinticPeakVelocity / s_velocity,
                                    std::sqrt(kQuinticPeakAcceleration / s_accel));
      } else if (s_velocity * s_velocity / s_accel >= 1.0) {
        // no room to cruise: a triangle reaching ds/dt = sqrt(a) at the middle
        segment.ramp = std::sqrt(1.0 / s_accel);
        segment.duration = 2.0 * segment.ramp;
        segment.peak_rate = s_accel * segment.ramp;
        segment.accel = s_accel;
      } else {
        segment.ramp = s_velocity / s_accel;
        segment.duration = 1.0 / s_velocity + segment.ramp;
        segment.peak_rate = s_velocity;
        segment.accel = s_accel;
      }
    }
    end += segment.duration;
    segments_.push_back(segment);
    segment_end_.push_back(end);
  }
}

void JointTrajectory::Profile(const Segment& segment, double t, double* s, double* ds,
                              double* dds) const {
  const double T = segment.duration;
  if (T <= 0.0 || t >= T) {
    *s = 1.0;
    *ds = *dds = 0.0;
    return;
  }
  if (t <= 0.0) {
    *s = *ds = *dds = 0.0;
    return;
  }
  if (profile_ == TimeProfile::kQuintic) {
    const double tau = t / T;
    const double tau2 = tau * tau;
    *s = tau2 * tau * (10.0 - 15.0 * tau + 6.0 * tau2);
    *ds = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2) / T;
    *dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2) / (T * T);
    return;
  }
  const double a = segment.accel;
  const double r = segment.ramp;
  if (t < r) {
    *s = 0.5 * a * t * t;
    *ds = a * t;
    *dds = a;
  } else if (t <= T - r) {
    *s = 0.5 * a * r * r + segment.peak_rate * (t - r);
    *ds = segment.peak_rate;
    *dds = 0.0;
  } else {
    const double left = T - t;
    *s = 1.0 - 0.5 * a * left * left;
    *ds = a * left;
    *dds = -a;
  }
}

JointSample JointTrajectory::Sample(double t) const {
  JointSample sample;
  const Eigen::Index n = waypoints_.front().size();
  sample.velocity = Eigen::VectorXd::Zero(n);
  sample.acceleration = Eigen::VectorXd::Zero(n);
  if (segments_.empty() || t <= 0.0) {
    sample.position = waypoints_.front();
    return sample;
  }
  if (t >= duration()) {
    sample.position = waypoints_.back();
    return sample;
  }
  const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(segment_end_.begin(), segment_end_.end(), t) - segment_end_.begin());
  const double start = k == 0 ? 0.0 : segment_end_[k - 1];
  double s = 0.0, ds = 0.0, dds = 0.0;
  Profile(segments_[k], t - start, &s, &ds, &dds);
  const Eigen::VectorXd D = waypoints_[k + 1] - waypoints_[k];
  sample.position = waypoints_[k] + s * D;
  sample.velocity = ds * D;
  sample.acceleration = dds * D;
  return sample;
}

}  // namespace kitchensim::control
