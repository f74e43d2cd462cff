#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <deque>

#include "perception/vision/visual_estimate.h"

namespace kitchensim::perception {

struct QualityMonitorOptions {
  /// A measurement is fresh while it is one of the last n frames (paper, sec. 4.2: "no new
  /// measurement in the last n time steps"); n = 1 drops availability on the first frame
  /// without a detection.
  int fresh_frames = 1;
  /// Detections whose spread gives the noise feature; the spread is taken once 3 are at hand.
  std::size_t noise_window = 5;
};

/// Per-camera, per-object quality bookkeeping across frames: completes the features that need
/// history (noise from the spread of recent estimates, freshness, availability). One per camera
/// and object per episode.
class VisualQualityMonitor {
 public:
  explicit VisualQualityMonitor(QualityMonitorOptions options = {}) : options_(options) {}

  /// Call once per camera frame slot, whether or not a frame arrived: for a frame that did not
  /// arrive, pass an estimate with detected = false. Sets features.link_up, fresh, availability
  /// and, with enough history, noise_m.
  void Update(VisualEstimate& estimate, bool link_up);

  void Reset();

 private:
  QualityMonitorOptions options_;
  int frames_since_detection_ = 1 << 20;
  std::deque<Eigen::Vector3d> recent_;
};

}  // namespace kitchensim::perception
