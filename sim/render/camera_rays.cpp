#include "sim/render/camera_rays.h"

#include <opencv2/calib3d.hpp>

#include "perception/vision/calibration_file.h"

namespace kitchensim::sim {

CameraRays::CameraRays(const perception::CameraModel& model) : model_(model) {
  perception::ValidateCameraModel(model, "<camera model>");
  const int w = model.width_px, h = model.height_px;
  std::vector<cv::Point2d> pixels;
  pixels.reserve(static_cast<std::size_t>(w) * h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) pixels.emplace_back(u, v);
  }
  // one batched call with the same termination as CameraModel::Normalize, so that a ray and the
  // perception side's bearing of the same pixel agree to the solver's precision
  std::vector<cv::Point2d> normalised;
  cv::undistortPoints(pixels, normalised, model.K, model.DistortionCoefficients(), cv::noArray(),
                      cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  d_C_.reserve(normalised.size());
  for (const cv::Point2d& n : normalised) {
    d_C_.emplace_back(static_cast<float>(n.x), static_cast<float>(n.y), 1.0f);
  }
}

}  // namespace kitchensim::sim
