#include "perception/vision/quality_monitor.h"

#include <cmath>

namespace kitchensim::perception {

void VisualQualityMonitor::Update(VisualEstimate& estimate, bool link_up,
                                  const Eigen::Isometry3d& X_FC) {
  QualityFeatures& q = estimate.features;
  const bool detected = link_up && estimate.detected;
  if (detected) {
    frames_since_detection_ = 0;
    recent_.push_back(X_FC * estimate.p_CO);
    while (recent_.size() > options_.noise_window) recent_.pop_front();
  } else if (frames_since_detection_ < (1 << 20)) {
    ++frames_since_detection_;
  }
  // a spread over estimates separated by a long gap would measure motion, not noise
  if (frames_since_detection_ >= static_cast<int>(options_.noise_window)) recent_.clear();

  q.link_up = link_up;
  q.fresh = frames_since_detection_ < options_.fresh_frames;
  q.availability = (q.link_up && q.fresh) ? 1.0 : 0.0;
  if (detected && recent_.size() >= 3) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : recent_) mean += p;
    mean /= static_cast<double>(recent_.size());
    double sum = 0.0;
    for (const Eigen::Vector3d& p : recent_) sum += (p - mean).squaredNorm();
    q.noise_m = std::sqrt(sum / static_cast<double>(recent_.size() - 1));
  }
  if (detected) {
    last_detected_ = q;
  } else if (q.fresh) {
    q.noise_m = last_detected_.noise_m;
    q.range_m = last_detected_.range_m;
    q.range_normalized = last_detected_.range_normalized;
    q.illumination = last_detected_.illumination;
  }
}

void VisualQualityMonitor::Reset() {
  frames_since_detection_ = 1 << 20;
  recent_.clear();
}

}  // namespace kitchensim::perception
