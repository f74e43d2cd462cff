#include "control/task/target_estimate.h"

#include <cmath>

namespace kitchensim::control {

void TargetEstimate::Reset(const Eigen::Vector3d& p_W) {
  p_W_ = p_W;
  variance_m2_ = std::numeric_limits<double>::infinity();
  time_s_ = -std::numeric_limits<double>::infinity();
  systematic_m2_ = 0.0;
  last_camera_ = -1;
  fused_s_.clear();
  inconsistent_ = 0;
}

bool TargetEstimate::Fuse(int camera, const Eigen::Vector3d& p_WO, double sigma_m,
                          double systematic_m, double time_s, const TargetFusion& fusion) {
  if (camera < 0 || !p_WO.allFinite() || !(sigma_m > 0.0) || !std::isfinite(sigma_m) ||
      !(systematic_m >= 0.0) || !std::isfinite(systematic_m)) {
    return false;
  }
  if (static_cast<int>(fused_s_.size()) <= camera) {
    fused_s_.resize(camera + 1, -std::numeric_limits<double>::infinity());
  }
  if (time_s <= fused_s_[camera]) return false;
  fused_s_[camera] = time_s;
  const double r = sigma_m * sigma_m;
  const double s = systematic_m * systematic_m;
  auto restart = [&] {
    p_W_ = p_WO;
    variance_m2_ = r + s;
    systematic_m2_ = s;
    last_camera_ = camera;
    inconsistent_ = 0;
  };
  if (!p_W_.allFinite() || !std::isfinite(variance_m2_)) {
    restart();
    time_s_ = time_s;
    return true;
  }
  // the object may have crept since the estimate's newest measurement
  if (time_s > time_s_) {
    const double creep_m = fusion.drift_mps * (time_s - time_s_);
    variance_m2_ += creep_m * creep_m;
    time_s_ = time_s;
  }
  const Eigen::Vector3d d = p_WO - p_W_;
  // |d|^2 of a consistent measurement has mean 3 (P + R) (three axes)
  const double spread_m2 = 3.0 * (variance_m2_ + r + s);
  if (d.squaredNorm() > fusion.gate_sigma * fusion.gate_sigma * spread_m2) {
    if (r + s > variance_m2_ && ++inconsistent_ < fusion.restart_count) return false;
    restart();  // the object moved
    return true;
  }
  inconsistent_ = 0;
  if (s == 0.0 && systematic_m2_ == 0.0) {
    // random errors only: the Kalman update
    const double k = variance_m2_ / (variance_m2_ + r);
    p_W_ += k * d;
    variance_m2_ *= 1.0 - k;
  } else if (camera == last_camera_) {
    // the same camera again: its systematic error is in the estimate already and cancels in d,
    // so the gain weighs the random shares; the systematic share stays the camera's
    const double random_m2 = variance_m2_ - systematic_m2_;
    const double k = random_m2 / (random_m2 + r);
    p_W_ += k * d;
    systematic_m2_ = std::pow((1.0 - k) * std::sqrt(systematic_m2_) + k * systematic_m, 2);
    variance_m2_ = (1.0 - k) * random_m2 + systematic_m2_;
  } else {
    // another camera: independent errors, each share through p' = (1 - k) p + k z
    const double k = variance_m2_ / (variance_m2_ + r + s);
    p_W_ += k * d;
    const double random_m2 = (1.0 - k) * (1.0 - k) * (variance_m2_ - systematic_m2_) + k * k * r;
    systematic_m2_ = (1.0 - k) * (1.0 - k) * systematic_m2_ + k * k * s;
    variance_m2_ = random_m2 + systematic_m2_;
  }
  last_camera_ = camera;
  return true;
}

}  // namespace kitchensim::control
