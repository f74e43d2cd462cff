#include "perception/vision/object_tracker.h"

#include <algorithm>
#include <opencv2/video/tracking.hpp>

namespace kitchensim::perception {
namespace {

cv::Mat ToMat(const Eigen::Vector3d& v) { return (cv::Mat_<double>(3, 1) << v.x(), v.y(), v.z()); }

cv::Mat ToMat(const Eigen::Matrix3d& m) {
  cv::Mat out(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.at<double>(i, j) = m(i, j);
  }
  return out;
}

// A cv::KalmanFilter for the constant-velocity model over dt, starting from (x, P).
cv::KalmanFilter MakeFilter(const cv::Mat& x, const cv::Mat& P, double dt, double accel_sigma) {
  cv::KalmanFilter kf(6, 3, 0, CV_64F);
  kf.transitionMatrix = cv::Mat::eye(6, 6, CV_64F);
  for (int i = 0; i < 3; ++i) kf.transitionMatrix.at<double>(i, i + 3) = dt;
  // discretised white acceleration: Q = q [dt^4/4 I, dt^3/2 I; dt^3/2 I, dt^2 I]
  const double q = accel_sigma * accel_sigma;
  kf.processNoiseCov = cv::Mat::zeros(6, 6, CV_64F);
  for (int i = 0; i < 3; ++i) {
    kf.processNoiseCov.at<double>(i, i) = q * dt * dt * dt * dt / 4.0;
    kf.processNoiseCov.at<double>(i, i + 3) = q * dt * dt * dt / 2.0;
    kf.processNoiseCov.at<double>(i + 3, i) = q * dt * dt * dt / 2.0;
    kf.processNoiseCov.at<double>(i + 3, i + 3) = q * dt * dt;
  }
  kf.measurementMatrix = cv::Mat::zeros(3, 6, CV_64F);
  for (int i = 0; i < 3; ++i) kf.measurementMatrix.at<double>(i, i) = 1.0;
  kf.statePost = x.clone();
  kf.errorCovPost = P.clone();
  return kf;
}

}  // namespace

ObjectTracker::FilterState ObjectTracker::Initial(const Measurement& m) const {
  FilterState state;
  state.time_s = m.time_s;
  state.x = cv::Mat::zeros(6, 1, CV_64F);
  m.z.copyTo(state.x.rowRange(0, 3));
  state.P = cv::Mat::zeros(6, 6, CV_64F);
  m.R.copyTo(state.P(cv::Rect(0, 0, 3, 3)));
  const double v2 = options_.initial_velocity_sigma * options_.initial_velocity_sigma;
  for (int i = 3; i < 6; ++i) state.P.at<double>(i, i) = v2;
  return state;
}

ObjectTracker::FilterState ObjectTracker::Predict(const FilterState& state, double time_s) const {
  const double dt = time_s - state.time_s;
  if (dt <= 0.0) return state;
  cv::KalmanFilter kf = MakeFilter(state.x, state.P, dt, options_.acceleration_sigma);
  kf.predict();
  return {time_s, kf.statePre.clone(), kf.errorCovPre.clone()};
}

ObjectTracker::FilterState ObjectTracker::Step(const FilterState& state,
                                               const Measurement& m) const {
  if (m.time_s - state.time_s > options_.reset_after_s) return Initial(m);
  cv::KalmanFilter kf = MakeFilter(state.x, state.P, std::max(0.0, m.time_s - state.time_s),
                                   options_.acceleration_sigma);
  kf.predict();
  kf.measurementNoiseCov = m.R.clone();
  kf.correct(m.z);
  return {m.time_s, kf.statePost.clone(), kf.errorCovPost.clone()};
}

void ObjectTracker::Replay() {
  has_current_ = has_anchor_ || !buffer_.empty();
  if (!has_current_) return;
  std::size_t i = 0;
  FilterState state;
  if (has_anchor_) {
    state = anchor_;
  } else {
    state = Initial(buffer_.front());
    i = 1;
  }
  for (; i < buffer_.size(); ++i) state = Step(state, buffer_[i]);
  current_ = state;
}

bool ObjectTracker::AddMeasurement(double time_s, const Eigen::Vector3d& p,
                                   const Eigen::Matrix3d& covariance) {
  const double newest =
      buffer_.empty() ? (has_anchor_ ? anchor_.time_s : time_s) : buffer_.back().time_s;
  if (time_s < newest - options_.max_lag_s || (has_anchor_ && time_s <= anchor_.time_s)) {
    ++rejected_count_;
    return false;
  }
  Measurement m{time_s, ToMat(p), ToMat(covariance)};
  const auto at =
      std::upper_bound(buffer_.begin(), buffer_.end(), time_s,
                       [](double t, const Measurement& other) { return t < other.time_s; });
  buffer_.insert(at, std::move(m));

  // fold measurements that can no longer be preceded by a late one into the anchor
  const double horizon = buffer_.back().time_s - options_.max_lag_s;
  while (buffer_.size() > 1 && buffer_.front().time_s < horizon) {
    anchor_ = has_anchor_ ? Step(anchor_, buffer_.front()) : Initial(buffer_.front());
    has_anchor_ = true;
    buffer_.pop_front();
  }
  Replay();
  return true;
}

TrackedPosition ObjectTracker::Estimate(double time_s) const {
  TrackedPosition out;
  if (!has_current_) return out;
  const FilterState state = Predict(current_, time_s);
  out.valid = true;
  out.time_s = state.time_s;
  for (int i = 0; i < 3; ++i) {
    out.p[i] = state.x.at<double>(i);
    out.v[i] = state.x.at<double>(i + 3);
    for (int j = 0; j < 3; ++j) out.covariance_p(i, j) = state.P.at<double>(i, j);
  }
  return out;
}

void ObjectTracker::Reset() {
  has_anchor_ = false;
  has_current_ = false;
  buffer_.clear();
  rejected_count_ = 0;
}

}  // namespace kitchensim::perception
