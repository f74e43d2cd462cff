#pragma once

#include <Eigen/Core>
#include <vector>

namespace kitchensim::control {

/// How a trajectory segment is timed.
enum class TimeProfile {
  kTrapezoidal,  ///< constant acceleration, cruise, constant deceleration: the shortest time
  kQuintic,      ///< fifth-order polynomial, zero velocity and acceleration at both ends
};

/// Position, velocity and acceleration of every joint at one instant (rad, rad/s, rad/s^2 or
/// m, m/s, m/s^2).
struct JointSample {
  Eigen::VectorXd position;
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;
};

/// A time-parameterised joint-space path through waypoints, at rest at each waypoint.
///
/// Each segment is a straight line in joint space, q(t) = q_a + (q_b - q_a) s(t) with s rising
/// from 0 to 1, so all joints start and stop together. The profile of s is the fastest one that
/// keeps every joint within its velocity and acceleration limits: for a trapezoid, ds/dt is
/// capped at min_i v_i / |D_i| and d2s/dt2 at min_i a_i / |D_i|; a quintic's peaks are 15/8 and
/// 10/sqrt(3) times its mean rates. A model-free value type: the episode runner samples it.
class JointTrajectory {
 public:
  /// @param waypoints at least one configuration, all of one size.
  /// @param velocity_limits, acceleration_limits one positive entry per joint.
  /// @throws std::invalid_argument on empty or mismatched inputs or non-positive limits.
  JointTrajectory(std::vector<Eigen::VectorXd> waypoints, const Eigen::VectorXd& velocity_limits,
                  const Eigen::VectorXd& acceleration_limits,
                  TimeProfile profile = TimeProfile::kTrapezoidal);

  /// Total duration, s.
  double duration() const { return segment_end_.empty() ? 0.0 : segment_end_.back(); }
  /// The state at time t (s from the start); before 0 the first waypoint, after the end the
  /// last, both at rest.
  JointSample Sample(double t) const;
  const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }

 private:
  struct Segment {
    double duration = 0.0;
    double ramp = 0.0;       // trapezoid: acceleration time
    double peak_rate = 0.0;  // trapezoid: cruise ds/dt
    double accel = 0.0;      // trapezoid: d2s/dt2 while ramping
  };
  // s, ds/dt, d2s/dt2 of a segment at local time t.
  void Profile(const Segment& segment, double t, double* s, double* ds, double* dds) const;

  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<Segment> segments_;
  std::vector<double> segment_end_;  // cumulative end times
  TimeProfile profile_;
};

}  // namespace kitchensim::control
