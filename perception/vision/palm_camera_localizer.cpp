#include "perception/vision/palm_camera_localizer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "perception/vision/calibration_file.h"

namespace kitchensim::perception {

namespace {

// The median over image rows of a silhouette's width in normalised coordinates, from its contour
// in pixels and undistorted (the same points in the same order). Off the principal point the
// sides of an upright cylinder seen from above slant in the image (vertical lines converge to
// the nadir), so its bounding box is wider than the cylinder; a row's cut across the slanted
// band is not (cos of the slant: 2 % at 11 deg). The median row is near the axis' middle,
// between the nearer top and the farther foot. The rim pixels' centres span one pixel less than
// the silhouette.
double MedianRowWidth(const std::vector<cv::Point2f>& contour_px,
                      const std::vector<cv::Point2f>& contour_n, double fx) {
  std::map<int, std::pair<float, float>> rows;  // pixel row -> min, max normalised x
  for (std::size_t i = 0; i < contour_px.size(); ++i) {
    const int row = static_cast<int>(std::lround(contour_px[i].y));
    auto [it, fresh] = rows.try_emplace(row, contour_n[i].x, contour_n[i].x);
    it->second.first = std::min(it->second.first, contour_n[i].x);
    it->second.second = std::max(it->second.second, contour_n[i].x);
  }
  std::vector<double> widths;
  for (const auto& [row, span] : rows) widths.push_back(span.second - span.first + 1.0 / fx);
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  return widths[widths.size() / 2];
}

}  // namespace

PalmCameraLocalizer::PalmCameraLocalizer(CameraModel model, PalmCameraLocalizerOptions options)
    : model_(std::move(model)), options_(options), detector_(options.detector) {
  ValidateCameraModel(model_, "<camera calibration>");
}

VisualEstimate PalmCameraLocalizer::Locate(
    const cv::Mat& image, const ColourRange& colour, double size_m, double time_s,
    const std::optional<Eigen::Vector3d>& p_C_expected) const {
  return *LocateIn(ImagePart::Whole(image), colour, size_m, time_s, p_C_expected);
}

std::optional<VisualEstimate> PalmCameraLocalizer::LocateInPart(
    const ImagePart& part, const ColourRange& colour, double size_m, double time_s,
    const Eigen::Vector3d& p_C_expected) const {
  return LocateIn(part, colour, size_m, time_s, p_C_expected);
}

// Locate on a part; nothing when the part is not the whole image and cannot tell (see
// LocateInPart), always an estimate on the whole image
std::optional<VisualEstimate> PalmCameraLocalizer::LocateIn(
    const ImagePart& part, const ColourRange& colour, double size_m, double time_s,
    const std::optional<Eigen::Vector3d>& p_C_expected) const {
  const cv::Mat& image = part.bgr;
  if (image.type() != CV_8UC3 || part.image_size != model_.size() ||
      (part.rect() & cv::Rect({0, 0}, part.image_size)) != part.rect()) {
    throw std::invalid_argument(
        "PalmCameraLocalizer: expected an 8-bit BGR image of the calibrated size");
  }
  if (!(size_m > 0.0)) throw std::invalid_argument("PalmCameraLocalizer: size_m must be positive");
  const bool whole = part.whole();
  VisualEstimate estimate;
  estimate.time_s = time_s;
  estimate.camera = "monocular";  // the caller names the camera
  estimate.features.illumination_image = whole ? MeanBrightness(image) : VisualEstimate::kNaN;
  estimate.features.illumination = estimate.features.illumination_image;

  std::optional<std::vector<Blob>> found =
      whole ? detector_.Detect(image, colour)
            : detector_.DetectInPart(image, part.origin, part.image_size, colour);
  if (!found) return std::nullopt;
  std::vector<Blob>& blobs = *found;
  std::optional<cv::Point2d> expected_px;
  if (p_C_expected && p_C_expected->z() > 0.0) {
    expected_px =
        model_.Project(cv::Vec3d(p_C_expected->x(), p_C_expected->y(), p_C_expected->z()));
    OrderByDistanceTo(blobs, *expected_px);
  }
  const Blob* blob = nullptr;
  for (const Blob& candidate : blobs) {
    if (!candidate.touches_border) {
      blob = &candidate;
      break;
    }
  }
  if (!whole) {
    // every region the whole image orders before the chosen one is in the part: nearer the
    // expected pixel than any inner edge
    if (!blob || !expected_px) return std::nullopt;
    if (cv::norm(blob->centroid_px - *expected_px) >= part.InnerEdgeDistance(*expected_px)) {
      return std::nullopt;
    }
  }
  if (blob == nullptr) return estimate;

  // undistort the contour: area and centroid in normalised coordinates (focal length 1)
  std::vector<cv::Point2f> contour_px(blob->contour.begin(), blob->contour.end());
  std::vector<cv::Point2f> contour_n;
  cv::undistortPoints(contour_px, contour_n, model_.K, model_.DistortionCoefficients(),
                      cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 1e-9));
  const cv::Moments moments_n = cv::moments(contour_n);
  const double contour_area_px = cv::contourArea(blob->contour);
  if (moments_n.m00 <= 0.0 || contour_area_px <= 0.0) {
    if (!whole) return std::nullopt;
    return estimate;
  }
  // the contour runs through the rim pixels' centres and so encloses less than the pixel count;
  // scale the undistorted area by the same ratio
  const double area_n = moments_n.m00 * blob->area_px / contour_area_px;
  const double diameter_n = 2.0 * std::sqrt(area_n / std::numbers::pi);
  const double x_n = moments_n.m10 / moments_n.m00;
  const double y_n = moments_n.m01 / moments_n.m00;
  const double f = std::sqrt(model_.fx() * model_.fy());

  Eigen::Vector3d p_CO;
  if (options_.silhouette == SilhouetteModel::kDisc) {
    const double z = size_m / diameter_n;
    p_CO = Eigen::Vector3d(x_n * z, y_n * z, z);
  } else if (options_.silhouette == SilhouetteModel::kUprightCylinder) {
    const double z = size_m / MedianRowWidth(contour_px, contour_n, model_.fx());
    p_CO = Eigen::Vector3d(x_n * z, y_n * z, z);
  } else {
    const double alpha = std::atan(0.5 * diameter_n);
    const double distance = 0.5 * size_m / std::sin(alpha);
    p_CO = distance * Eigen::Vector3d(x_n, y_n, 1.0).normalized();
  }

  // covariance: depth from the relative diameter and size errors, lateral from the centroid
  const double z = p_CO.z();
  const double diameter_px = diameter_n * f;
  const double rel_z =
      std::hypot(options_.diameter_sigma_px / diameter_px, options_.size_relative_sigma);
  const double sigma_n = options_.centroid_sigma_px / f;
  const Eigen::Vector3d ray(x_n, y_n, 1.0);
  Eigen::Matrix3d covariance = (rel_z * z) * (rel_z * z) * ray * ray.transpose();
  covariance(0, 0) += z * z * sigma_n * sigma_n;
  covariance(1, 1) += z * z * sigma_n * sigma_n;

  estimate.detected = true;
  estimate.p_CO = p_CO;
  estimate.covariance = covariance;
  estimate.pixel_px = model_.Project(cv::Vec3d(p_CO.x(), p_CO.y(), p_CO.z()));
  estimate.apparent_diameter_px = diameter_px;
  estimate.box_px = blob->bbox;

  QualityFeatures& q = estimate.features;
  const cv::Rect& box = blob->bbox;
  const std::optional<double> around = part.MeanBrightness(
      cv::Rect(box.x - box.width / 2, box.y - box.height / 2, 2 * box.width, 2 * box.height));
  if (!around) return std::nullopt;
  q.illumination = *around;
  q.range_m = p_CO.norm();
  q.range_normalized = options_.good_range.Normalized(q.range_m);
  q.noise_m = std::sqrt(covariance.trace());
  q.fresh = true;
  q.availability = 1.0;
  return estimate;
}

}  // namespace kitchensim::perception
