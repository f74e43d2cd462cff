#include "control/task/target_estimate.h"

#include <cmath>

namespace kitchensim::control {

void TargetEstimate::Reset(const Eigen::Vector3d& p_W) {
  p_W_ = p_W;
  variance_m2_ = std::numeric_limits<double>::infinity();
  time_s_ = -std::numeric_limits<double>::infinity();
  fused_s_.clear();
  inconsistent_ = 0;
}

bool TargetEstimate::Fuse(int camera, const Eigen::Vector3d& p_WO, double sigma_m, double time_s,
                          const TargetFusion& fusion) {
  if (camera < 0 || !p_WO.allFinite() || !(sigma_m > 0.0) || !std::isfinite(sigma_m)) {
    return false;
  }
  if (static_cast<int>(fused_s_.size()) <= camera) {
    fused_s_.resize(camera + 1, -std::numeric_limits<double>::infinity());
  }
  if (time_s <= fused_s_[camera]) return false;
  fused_s_[camera] = time_s;
  const double r = sigma_m * sigma_m;
  if (!p_W_.allFinite() || !std::isfinite(variance_m2_)) {
    p_W_ = p_WO;
    variance_m2_ = r;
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
  const double spread_m2 = 3.0 * (variance_m2_ + r);
  if (d.squaredNorm() > fusion.gate_sigma * fusion.gate_sigma * spread_m2) {
    if (r > variance_m2_ && ++inconsistent_ < fusion.restart_count) return false;
    p_W_ = p_WO;  // the object moved
    variance_m2_ = r;
    inconsistent_ = 0;
    return true;
  }
  inconsistent_ = 0;
  const double k = variance_m2_ / (variance_m2_ + r);
  p_W_ += k * d;
  variance_m2_ *= 1.0 - k;
  return true;
}

}  // namespace kitchensim::control
