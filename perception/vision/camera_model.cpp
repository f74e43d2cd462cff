#include "perception/vision/camera_model.h"

#include <opencv2/calib3d.hpp>
#include <vector>

namespace kitchensim::perception {

cv::Vec<double, CameraModel::kDistortionTerms> MakeDistortion(std::initializer_list<double> terms) {
  CV_Assert(terms.size() <= CameraModel::kDistortionTerms);
  auto dist = cv::Vec<double, CameraModel::kDistortionTerms>::all(0.0);
  int i = 0;
  for (const double t : terms) dist[i++] = t;
  return dist;
}

int CameraModel::DistortionTerms() const {
  int last = -1;  // the last non-zero term
  for (int i = 0; i < kDistortionTerms; ++i) {
    if (dist[i] != 0.0) last = i;
  }
  for (const int n : {5, 8, 12}) {
    if (last < n) return n;
  }
  return kDistortionTerms;
}

cv::Mat CameraModel::DistortionCoefficients() const {
  cv::Mat row(1, DistortionTerms(), CV_64F);
  for (int i = 0; i < row.cols; ++i) row.at<double>(0, i) = dist[i];
  return row;
}

cv::Point2d CameraModel::Project(const cv::Vec3d& p_CX) const {
  if (DistortionTerms() > 5) {
    // the rational, thin-prism and tilt terms as OpenCV itself applies them
    const std::vector<cv::Point3d> in{cv::Point3d(p_CX[0], p_CX[1], p_CX[2])};
    std::vector<cv::Point2d> out;
    cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, DistortionCoefficients(), out);
    return out[0];
  }
  const double x = p_CX[0] / p_CX[2];
  const double y = p_CX[1] / p_CX[2];
  const double k1 = dist[0], k2 = dist[1], p1 = dist[2], p2 = dist[3], k3 = dist[4];
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return {fx() * xd + K(0, 1) * yd + cx(), fy() * yd + cy()};
}

cv::Point2d CameraModel::Normalize(const cv::Point2d& pixel) const {
  std::vector<cv::Point2d> in{pixel}, out;
  // more iterations than OpenCV's default 5: wide-angle palm cameras have strong distortion
  cv::undistortPoints(in, out, K, DistortionCoefficients(), cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  return out[0];
}

cv::Vec3d CameraModel::Bearing(const cv::Point2d& pixel) const {
  const cv::Point2d n = Normalize(pixel);
  return cv::normalize(cv::Vec3d(n.x, n.y, 1.0));
}

bool CameraModel::Contains(const cv::Point2d& pixel) const {
  return pixel.x >= -0.5 && pixel.y >= -0.5 && pixel.x < width_px - 0.5 &&
         pixel.y < height_px - 0.5;
}

}  // namespace kitchensim::perception
