#include "control/task/target_estimate.h"

#include <algorithm>
#include <cmath>

namespace kitchensim::control {

double TargetEstimate::systematic_m2() const {
  double v = 0.0;
  for (const double a : systematic_m_) v += a * a;
  return v;
}

double TargetEstimate::variance_m2() const {
  return known_ ? systematic_m2() + random_m2_ : std::numeric_limits<double>::infinity();
}

void TargetEstimate::Reset(const Eigen::Vector3d& p_W) {
  p_W_ = p_W;
  felt_W_.setZero();
  known_ = false;
  time_s_ = -std::numeric_limits<double>::infinity();
  fused_s_.clear();
  inconsistent_ = 0;
}

void TargetEstimate::Restart(int camera, const Eigen::Vector3d& p_WO, double r, double s) {
  p_W_ = p_WO;
  felt_W_.setZero();
  known_ = true;
  random_m2_ = r;
  std::fill(systematic_m_.begin(), systematic_m_.end(), 0.0);
  systematic_m_[camera] = s;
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
  if (static_cast<int>(systematic_m_.size()) <= camera) systematic_m_.resize(camera + 1, 0.0);
  const double r = sigma_m * sigma_m;
  const double s = systematic_m;
  if (!known_) {
    Restart(camera, p_WO, r, s);
    time_s_ = time_s;
    return true;
  }
  // the object may have crept since the estimate's newest measurement
  if (time_s > time_s_) {
    const double creep_m = fusion.drift_mps * (time_s - time_s_);
    random_m2_ += creep_m * creep_m;
    time_s_ = time_s;
  }
  // what the camera's systematic error contributes already (A), and all the rest of V (O)
  const double a = systematic_m_[camera];
  const double others_m2 = variance_m2() - a * a;
  // the difference z - p^ shares the camera's draw with the estimate: its variance per axis
  const double innovation_m2 = others_m2 + (s - a) * (s - a) + r;
  const Eigen::Vector3d d = p_WO - p_W_;
  // |d|^2 of a consistent measurement has mean 3 * innovation_m2 (three axes)
  if (d.squaredNorm() > fusion.gate_sigma * fusion.gate_sigma * 3.0 * innovation_m2) {
    if (r + s * s > variance_m2() && ++inconsistent_ < fusion.restart_count) return false;
    Restart(camera, p_WO, r, s);  // the object moved
    return true;
  }
  inconsistent_ = 0;
  // p' = (1 - k) p^ + k z minimises V' = sum_(other c) ((1 - k) A_c)^2 + ((1 - k) a + k s)^2 +
  // (1 - k)^2 R + k^2 r; a frame that would add more shared error than it removes gets k = 0
  const double k =
      innovation_m2 > 0.0 ? std::clamp((others_m2 - a * (s - a)) / innovation_m2, 0.0, 1.0) : 0.0;
  p_W_ += k * d;
  for (double& other : systematic_m_) other *= 1.0 - k;
  systematic_m_[camera] += k * s;
  random_m2_ = (1.0 - k) * (1.0 - k) * random_m2_ + k * k * r;
  return true;
}

}  // namespace kitchensim::control
