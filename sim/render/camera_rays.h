#pragma once

#include <Eigen/Core>
#include <vector>

#include "perception/vision/camera_model.h"

namespace kitchensim::sim {

/// The ray through every pixel of a camera, computed once per camera model (undistortion is the
/// costly, iterative part of rendering a frame and does not change between frames).
///
/// Directions are in the camera's optical frame C (z forward, x right, y down) and are not unit
/// length: each is (x_n, y_n, 1) with (x_n, y_n) the pixel's undistorted normalised coordinates,
/// so a hit at ray parameter t lies at depth z_C = t along the optical axis (OpenCV's depth).
class CameraRays {
 public:
  /// @throws InputError (source "<camera model>") for a model with a non-positive size or focal
  ///         length.
  explicit CameraRays(const perception::CameraModel& model);

  const perception::CameraModel& model() const { return model_; }
  int width_px() const { return model_.width_px; }
  int height_px() const { return model_.height_px; }
  /// Direction of pixel (u, v) in C, row-major (index v * width + u).
  const Eigen::Vector3f& d_C(int u, int v) const { return d_C_[v * model_.width_px + u]; }
  const std::vector<Eigen::Vector3f>& directions() const { return d_C_; }

 private:
  perception::CameraModel model_;
  std::vector<Eigen::Vector3f> d_C_;
};

}  // namespace kitchensim::sim
