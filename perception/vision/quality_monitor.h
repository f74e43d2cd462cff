#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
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
  /// and, with enough history, noise_m. A slot without a detection that is still fresh carries
  /// the last detection's noise, range and object illumination: the measurement the decision
  /// still relies on.
  /// @param X_FC the camera's pose, when the image was taken, in a frame F that is fixed while
  ///        the object stands still (the world, for a camera on a moving head or hand): the
  ///        spread is measured in F, so that the camera's own motion does not count as noise.
  ///        Identity (the default) measures it in the camera frame, right for a fixed camera.
  void Update(VisualEstimate& estimate, bool link_up,
              const Eigen::Isometry3d& X_FC = Eigen::Isometry3d::Identity());

  void Reset();

 private:
  QualityMonitorOptions options_;
  int frames_since_detection_ = 1 << 20;
  std::deque<Eigen::Vector3d> recent_;
  QualityFeatures last_detected_;  // the features of the newest detection
};

}  // namespace kitchensim::perception
