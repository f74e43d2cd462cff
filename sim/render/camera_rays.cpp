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
  constexpr int kLanes = kTile * kTile;
  tiles_x_ = static_cast<std::size_t>((w + kTile - 1) / kTile);
  const std::size_t tiles_y = static_cast<std::size_t>((h + kTile - 1) / kTile);
  tiles_.assign(tiles_x_ * tiles_y * 2 * kLanes, 0.0f);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const cv::Point2d& n = normalised[static_cast<std::size_t>(v) * w + u];
      const std::size_t x = XIndex(u, v);
      tiles_[x] = static_cast<float>(n.x);
      tiles_[x + kLanes] = static_cast<float>(n.y);
    }
  }
}

}  // namespace kitchensim::sim
