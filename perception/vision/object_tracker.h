#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <opencv2/core.hpp>

namespace kitchensim::perception {

struct ObjectTrackerOptions {
  /// White-acceleration spectral density of the constant-velocity model [m/s^2]: a cup slid or
  /// carried on a table changes speed by about this much per second.
  double acceleration_sigma = 0.5;
  double initial_velocity_sigma = 0.5;  ///< 1-sigma speed before the second measurement [m/s]
  /// Measurements up to this much older than the newest are merged in time order; older ones
  /// are rejected [s].
  double max_lag_s = 0.5;
  /// Without a measurement for this long, the next one restarts the track [s].
  double reset_after_s = 2.0;
};

/// A smoothed position and velocity at one time. Frame: that of the measurements.
struct TrackedPosition {
  bool valid = false;  ///< false before the first measurement
  double time_s = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();             ///< [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();             ///< [m/s]
  Eigen::Matrix3d covariance_p = Eigen::Matrix3d::Zero();  ///< [m^2]
};

/// Smooths one object's position estimates with a constant-velocity Kalman filter
/// (cv::KalmanFilter, state [p; v]). Missing measurements are simply not added: Estimate()
/// predicts across the gap and the covariance grows. A late measurement (taken before the
/// newest one already added, as a slow camera delivers) is inserted in time order and the
/// filter is re-run over the buffered measurements, so the result does not depend on arrival
/// order.
class ObjectTracker {
 public:
  explicit ObjectTracker(ObjectTrackerOptions options = {}) : options_(options) {}

  /// Adds a measurement of position p [m] with covariance [m^2] taken at time_s.
  /// @return false when it is older than max_lag_s behind the newest and was dropped.
  bool AddMeasurement(double time_s, const Eigen::Vector3d& p, const Eigen::Matrix3d& covariance);
  /// The track predicted to time_s (at or after the newest measurement; earlier times return the
  /// filtered state at the newest measurement).
  TrackedPosition Estimate(double time_s) const;
  void Reset();

  std::size_t rejected_count() const { return rejected_count_; }

 private:
  struct Measurement {
    double time_s;
    cv::Mat z;  // 3x1
    cv::Mat R;  // 3x3
  };
  struct FilterState {
    double time_s = 0.0;
    cv::Mat x;  // 6x1
    cv::Mat P;  // 6x6
  };

  FilterState Initial(const Measurement& m) const;
  FilterState Step(const FilterState& state, const Measurement& m) const;
  FilterState Predict(const FilterState& state, double time_s) const;
  void Replay();

  ObjectTrackerOptions options_;
  bool has_anchor_ = false;
  FilterState anchor_;  // the filter after the last measurement folded out of the buffer
  std::deque<Measurement> buffer_;  // measurements within max_lag_s of the newest, in time order
  FilterState current_;             // anchor_ advanced through buffer_
  bool has_current_ = false;
  std::size_t rejected_count_ = 0;
};

}  // namespace kitchensim::perception
