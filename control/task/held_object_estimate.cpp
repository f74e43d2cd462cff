#include "control/task/held_object_estimate.h"

#include <cmath>

namespace kitchensim::control {

void HeldObjectEstimate::Reset() { *this = HeldObjectEstimate(); }

void HeldObjectEstimate::Begin(const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& p_W_target,
                               double sigma_m) {
  Reset();
  holding_ = true;
  vision_ = p_W_target.allFinite() && std::isfinite(sigma_m) && sigma_m > 0.0;
  if (vision_) {
    p_E_vision_ = X_WE.inverse() * p_W_target;
    vision_var_ = sigma_m * sigma_m;
  }
}

void HeldObjectEstimate::AddPressure(const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& p_W,
                                     double accuracy_m) {
  if (!holding_ || !p_W.allFinite()) return;
  p_E_pressure_sum_ += X_WE.inverse() * p_W;
  ++pressure_count_;
  pressure_var_ = accuracy_m * accuracy_m;
}

Eigen::Vector3d HeldObjectEstimate::p_E() const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  if (!holding_) return p;
  if (pressure_count_ == 0) {
    if (vision_) p = p_E_vision_;
  } else {
    p = p_E_pressure_sum_ / pressure_count_;
    if (vision_ && pressure_var_ > 0.0) {
      const double w_vision = 1.0 / vision_var_, w_pressure = 1.0 / pressure_var_;
      p = (w_vision * p_E_vision_ + w_pressure * p) / (w_vision + w_pressure);
    }
  }
  p.z() = 0.0;
  return p;
}

Eigen::Vector3d HeldObjectEstimate::TcpFor(const Eigen::Vector3d& p_W_object,
                                           const Eigen::Matrix3d& R_WE) const {
  Eigen::Vector3d shift = R_WE * p_E();
  shift.z() = 0.0;
  return p_W_object - shift;
}

}  // namespace kitchensim::control
