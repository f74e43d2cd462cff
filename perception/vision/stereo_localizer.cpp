#include "perception/vision/stereo_localizer.h"

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/input_error.h"

namespace kitchensim::perception {
namespace internal {

double BisectorCoordinate(double centre_px, double half_extent_px, double f, double c) {
  const double lo = std::atan((centre_px - half_extent_px - c) / f);
  const double hi = std::atan((centre_px + half_extent_px - c) / f);
  return c + f * std::tan(0.5 * (lo + hi));
}

cv::Point2d SilhouetteCentrePixel(const Blob& blob, double f, double cx, double cy) {
  return {BisectorCoordinate(blob.centroid_px.x, blob.half_extent_px.x, f, cx),
          BisectorCoordinate(blob.centroid_px.y, blob.half_extent_px.y, f, cy)};
}

}  // namespace internal

StereoLocalizer::StereoLocalizer(StereoCameraModel model, StereoLocalizerOptions options)
    : model_(std::move(model)), options_(options), detector_(options.detector) {
  if (model_.left.size() != model_.right.size()) {
    throw InputError("<stereo calibration>", 0, "image_width",
                     "left and right images must have the same size");
  }
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(model_.left.K, model_.left.DistortionCoefficients(), model_.right.K,
                    model_.right.DistortionCoefficients(), model_.left.size(), model_.R, model_.T,
                    R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, -1.0);
  R1_ = cv::Matx33d(R1);
  P1_ = cv::Matx34d(P1);
  P2_ = cv::Matx34d(P2);
  // horizontal pair: P2 = [f 0 cx -f*b; ...] with the right camera to the right of the left one
  baseline_m_ = -P2_(0, 3) / P2_(0, 0);
  if (!(baseline_m_ > 0.0) || std::abs(P2_(1, 3)) > 1e-9 * std::abs(P2_(0, 3))) {
    throw InputError("<stereo calibration>", 0, "T",
                     "expected a horizontal stereo pair with the right camera to the right of "
                     "the left one (T[0] < 0)");
  }
  cv::initUndistortRectifyMap(model_.left.K, model_.left.DistortionCoefficients(), R1, P1,
                              model_.left.size(), CV_32FC1, map_left_x_, map_left_y_);
  cv::initUndistortRectifyMap(model_.right.K, model_.right.DistortionCoefficients(), R2, P2,
                              model_.right.size(), CV_32FC1, map_right_x_, map_right_y_);
  bounds_[0] = TileBounds(map_left_x_);
  bounds_[1] = TileBounds(map_left_y_);
  bounds_[2] = TileBounds(map_right_x_);
  bounds_[3] = TileBounds(map_right_y_);
}

cv::Mat StereoLocalizer::Rectify(const cv::Mat& image, int camera) const {
  cv::Mat rectified;
  if (camera == 0) {
    cv::remap(image, rectified, map_left_x_, map_left_y_, cv::INTER_LINEAR);
  } else {
    cv::remap(image, rectified, map_right_x_, map_right_y_, cv::INTER_LINEAR);
  }
  return rectified;
}

std::optional<cv::Point2d> StereoLocalizer::RectifiedPixel(const Eigen::Vector3d& p_C) const {
  const cv::Vec3d p_R = R1_ * cv::Vec3d(p_C.x(), p_C.y(), p_C.z());
  if (!(p_R[2] > 0.0)) return std::nullopt;
  return cv::Point2d(P1_(0, 0) * p_R[0] / p_R[2] + P1_(0, 2),
                     P1_(1, 1) * p_R[1] / p_R[2] + P1_(1, 2));
}

// the right blob that pairs with `left`: on its row, of similar area, at positive disparity;
// among those the one closest in row and area (null: none)
const Blob* StereoLocalizer::Partner(const Blob& l, const std::vector<Blob>& right_blobs) const {
  const double max_disparity = max_disparity_px();
  const Blob* best_right = nullptr;
  double best_score = 1e300;
  for (const Blob& r : right_blobs) {
    const double row = std::abs(l.centroid_px.y - r.centroid_px.y);
    const double disparity = l.centroid_px.x - r.centroid_px.x;
    const double area_ratio = std::max(l.area_px, r.area_px) / std::min(l.area_px, r.area_px);
    if (row > options_.max_row_difference_px || disparity < options_.min_disparity_px ||
        disparity > max_disparity || area_ratio > options_.max_area_ratio) {
      continue;
    }
    const double score = row / options_.max_row_difference_px + std::log(area_ratio);
    if (score < best_score) {
      best_score = score;
      best_right = &r;
    }
  }
  return best_right;
}

namespace {

void CheckImage(const cv::Mat& image, const cv::Size& calibrated) {
  if (image.type() != CV_8UC3 || image.size() != calibrated) {
    throw std::invalid_argument(
        "StereoLocalizer: expected 8-bit BGR images of the calibrated size");
  }
}

// the illumination window of a detection: twice its bounding box, about its centre
cv::Rect AroundBox(const cv::Rect& box) {
  return {box.x - box.width / 2, box.y - box.height / 2, 2 * box.width, 2 * box.height};
}

}  // namespace

StereoLocalizer::LeftDetections StereoLocalizer::DetectLeft(
    const cv::Mat& left, const ColourRange& colour, double time_s,
    const std::optional<Eigen::Vector3d>& p_C_expected) const {
  CheckImage(left, model_.left.size());
  LeftDetections out;
  out.none.time_s = time_s;
  out.none.camera = "stereo";  // the caller names the pair
  out.none.features.illumination_image = MeanBrightness(left);
  out.none.features.illumination = out.none.features.illumination_image;
  out.rectified = Rectify(left, 0);
  out.blobs = detector_.Detect(out.rectified, colour);
  if (p_C_expected) {
    if (const auto px = RectifiedPixel(*p_C_expected)) OrderByDistanceTo(out.blobs, *px);
  }
  return out;
}

VisualEstimate StereoLocalizer::Paired(const LeftDetections& left, const Blob& l, const Blob& r,
                                       double time_s) const {
  VisualEstimate e = Triangulate(l, r, MeanBrightness(left.rectified, AroundBox(l.bbox)), time_s);
  e.features.illumination_image = left.none.features.illumination_image;
  return e;
}

// match: the first left blob (the largest, or the nearest the expected) with a partner
VisualEstimate StereoLocalizer::PairWhole(const LeftDetections& left, const cv::Mat& right,
                                          const ColourRange& colour, double time_s) const {
  CheckImage(right, model_.left.size());
  const std::vector<Blob> right_blobs = detector_.Detect(Rectify(right, 1), colour);
  for (const Blob& l : left.blobs) {
    if (const Blob* r = Partner(l, right_blobs)) return Paired(left, l, *r, time_s);
  }
  return left.none;
}

VisualEstimate StereoLocalizer::Locate(const cv::Mat& left, const cv::Mat& right,
                                       const ColourRange& colour, double time_s,
                                       const std::optional<Eigen::Vector3d>& p_C_expected) const {
  return PairWhole(DetectLeft(left, colour, time_s, p_C_expected), right, colour, time_s);
}

VisualEstimate StereoLocalizer::LocateInBands(
    const cv::Mat& left, const std::function<ImagePart(const cv::Rect& raw)>& right_raw,
    const ColourRange& colour, double time_s,
    const std::optional<Eigen::Vector3d>& p_C_expected) const {
  const LeftDetections detections = DetectLeft(left, colour, time_s, p_C_expected);
  const cv::Size size = model_.left.size();
  // a left blob's partner lies in its band, so the band's blobs pair it as the whole image's
  // do; a band that cannot tell (a region cut by its edge) is widened, and then the whole right
  // image is paired as Locate does
  for (const Blob& l : detections.blobs) {
    LeftSighting band;
    SetRightBand(l, size, &band);
    if (band.right_band.empty()) continue;  // no column of positive disparity in the image
    std::optional<std::vector<Blob>> right_blobs;
    for (std::optional<cv::Rect> part = band.right_band; part && !right_blobs;) {
      const ImagePart raw = right_raw(RawWindowFor(*part, 1));
      CutEdges cut;
      right_blobs =
          detector_.DetectInPart(RectifyPart(raw, *part, 1).bgr, part->tl(), size, colour, &cut);
      if (!right_blobs) part = Widened(*part, cut, size);
    }
    if (!right_blobs) {
      const ImagePart whole = right_raw(cv::Rect({0, 0}, size));
      if (!whole.whole()) throw std::logic_error("StereoLocalizer: the right image is not whole");
      return PairWhole(detections, whole.bgr, colour, time_s);
    }
    if (const Blob* r = Partner(l, *right_blobs)) return Paired(detections, l, *r, time_s);
  }
  return detections.none;
}

VisualEstimate StereoLocalizer::Triangulate(const Blob& left, const Blob& right,
                                            double illumination, double time_s) const {
  VisualEstimate estimate;
  estimate.time_s = time_s;
  estimate.camera = "stereo";
  estimate.features.illumination_image = VisualEstimate::kNaN;
  const Blob* best_left = &left;
  const Blob* best_right = &right;
  // triangulate in the rectified left frame: z = f b / d
  const double f = P1_(0, 0), cx = P1_(0, 2), cy = P1_(1, 2), b = baseline_m_;
  const cv::Point2d centre_l = internal::SilhouetteCentrePixel(*best_left, f, cx, cy);
  const cv::Point2d centre_r = internal::SilhouetteCentrePixel(*best_right, f, cx, cy);
  const double u_l = centre_l.x, u_r = centre_r.x;
  const double v = 0.5 * (centre_l.y + centre_r.y);
  const double d = u_l - u_r;
  const cv::Vec3d p_rect((u_l - cx) * b / d, (v - cy) * b / d, f * b / d);

  // first-order propagation of independent centroid noise sigma_p = sigma_d / sqrt(2) in u_L,
  // u_R and the two rows (their mean has variance sigma_p^2 / 2)
  const double raw_f = std::sqrt(model_.left.fx() * model_.left.fy());
  const double sigma_d = options_.disparity_sigma_px * f / raw_f;
  const double sigma_p2 = 0.5 * sigma_d * sigma_d;
  const cv::Vec3d J_ul(b / d - (u_l - cx) * b / (d * d), -(v - cy) * b / (d * d), -f * b / (d * d));
  const cv::Vec3d J_ur((u_l - cx) * b / (d * d), (v - cy) * b / (d * d), f * b / (d * d));
  const cv::Vec3d J_v(0.0, b / d, 0.0);
  const cv::Matx33d cov_rect =
      sigma_p2 * (J_ul * J_ul.t() + J_ur * J_ur.t()) + 0.5 * sigma_p2 * (J_v * J_v.t());
  const cv::Vec3d p_C = R1_.t() * p_rect;
  const cv::Matx33d cov_C = R1_.t() * cov_rect * R1_;

  estimate.detected = true;
  for (int i = 0; i < 3; ++i) {
    estimate.p_CO[i] = p_C[i];
    for (int j = 0; j < 3; ++j) estimate.covariance(i, j) = cov_C(i, j);
  }
  // the raw-image pixel of the object: project back through the left camera
  estimate.pixel_px = model_.left.Project(p_C);
  estimate.disparity_px = d;
  estimate.box_px = best_left->bbox;
  estimate.row_residual_px = best_left->centroid_px.y - best_right->centroid_px.y;

  QualityFeatures& q = estimate.features;
  q.illumination = illumination;
  q.range_m = cv::norm(p_C);
  q.range_normalized = options_.good_range.Normalized(q.range_m);
  // a row residual beyond the centroid noise is evidence of a mismatch or a drifted calibration
  const double row_error_m = estimate.row_residual_px * p_rect[2] / f;
  q.noise_m = std::sqrt(cv::trace(cov_C) + row_error_m * row_error_m);
  q.fresh = true;
  q.availability = 1.0;
  return estimate;
}

double StereoLocalizer::max_disparity_px() const {
  return options_.min_range_m > 0.0 ? P1_(0, 0) * baseline_m_ / options_.min_range_m
                                    : std::numeric_limits<double>::infinity();
}

cv::Rect StereoLocalizer::RawWindowFor(const cv::Rect& rectified, int camera) const {
  const cv::Rect image({0, 0}, model_.left.size());
  const cv::Rect r = rectified & image;
  if (r.empty()) return {};
  double x_lo, x_hi, y_lo, y_hi;
  bounds_[camera == 0 ? 0 : 2].MinMax(r, &x_lo, &x_hi);
  bounds_[camera == 0 ? 1 : 3].MinMax(r, &y_lo, &y_hi);
  // bilinear reads floor(x) and floor(x) + 1 after rounding x to 1/32 px: one more to spare
  const auto lo = [](double v) { return static_cast<int>(std::floor(std::max(v, -4.0))) - 1; };
  const auto hi = [](double v, int n) {
    return static_cast<int>(std::floor(std::min(v, n + 4.0))) + 3;
  };
  return cv::Rect(cv::Point(lo(x_lo), lo(y_lo)),
                  cv::Point(hi(x_hi, image.width), hi(y_hi, image.height))) &
         image;
}

ImagePart StereoLocalizer::RectifyPart(const ImagePart& raw, const cv::Rect& rectified,
                                       int camera) const {
  const cv::Mat& mx = camera == 0 ? map_left_x_ : map_right_x_;
  const cv::Mat& my = camera == 0 ? map_left_y_ : map_right_y_;
  // the maps shifted to the part's pixels: x - origin is exact in float (the difference of a
  // float and an integer of no greater magnitude), so bilinear weights are the whole image's
  const cv::Mat part_x = mx(rectified) - static_cast<float>(raw.origin.x);
  const cv::Mat part_y = my(rectified) - static_cast<float>(raw.origin.y);
  ImagePart out;
  cv::remap(raw.bgr, out.bgr, part_x, part_y, cv::INTER_LINEAR);
  out.origin = rectified.tl();
  out.image_size = model_.left.size();
  return out;
}

void StereoLocalizer::SetRightBand(const Blob& l, const cv::Size& image_size,
                                   LeftSighting* out) const {
  // a partner's centroid is within max_row_difference_px of the blob's row and left of its
  // centroid; a region beyond the band's rows or right edge has its centroid beyond them too
  const int spare = static_cast<int>(std::ceil(options_.max_row_difference_px)) +
                    l.bbox.height / 2 + 2 * std::max(0, options_.detector.open_radius_px) + 2;
  const double max_disparity = max_disparity_px();
  const int x0 = std::isfinite(max_disparity)
                     ? static_cast<int>(std::floor(l.centroid_px.x - max_disparity)) - 1
                     : 0;
  const cv::Rect image({0, 0}, image_size);
  const cv::Point tl(std::max(0, x0), l.bbox.y - spare);
  const cv::Point br(l.bbox.br().x + l.bbox.width / 2 + spare, l.bbox.br().y + spare);
  out->right_band = cv::Rect(tl, br) & image;
}

std::optional<cv::Rect> StereoLocalizer::Widened(const cv::Rect& part, const CutEdges& cut,
                                                 const cv::Size& image_size) {
  if (cut.left || cut.right || !(cut.top || cut.bottom)) return std::nullopt;
  const int top = cut.top ? 0 : part.y;
  const int bottom = cut.bottom ? image_size.height : part.y + part.height;
  const cv::Rect widened =
      cv::Rect(part.x, top, part.width, bottom - top) & cv::Rect({0, 0}, image_size);
  if (widened == part) return std::nullopt;
  return widened;
}

std::optional<StereoLocalizer::LeftSighting> StereoLocalizer::LocateLeftInPart(
    const ImagePart& left_rect, const ColourRange& colour,
    const Eigen::Vector3d& p_C_expected) const {
  std::optional<std::vector<Blob>> blobs =
      detector_.DetectInPart(left_rect.bgr, left_rect.origin, left_rect.image_size, colour);
  const auto px = RectifiedPixel(p_C_expected);
  if (!blobs || blobs->empty() || !px) return std::nullopt;
  OrderByDistanceTo(*blobs, *px);
  const Blob& l = blobs->front();
  // every left region the whole image orders before this one is in the part
  if (cv::norm(l.centroid_px - *px) >= left_rect.InnerEdgeDistance(*px)) return std::nullopt;
  const std::optional<double> illumination = left_rect.MeanBrightness(AroundBox(l.bbox));
  if (!illumination) return std::nullopt;
  LeftSighting out;
  out.blob = l;
  out.illumination = *illumination;
  SetRightBand(l, left_rect.image_size, &out);
  return out;
}

std::optional<VisualEstimate> StereoLocalizer::LocateRightInPart(const LeftSighting& left,
                                                                 const ImagePart& right_rect,
                                                                 const ColourRange& colour,
                                                                 double time_s,
                                                                 CutEdges* cut) const {
  if (cut) *cut = CutEdges{};
  if ((right_rect.rect() & left.right_band) != left.right_band) return std::nullopt;
  const std::optional<std::vector<Blob>> right_blobs =
      detector_.DetectInPart(right_rect.bgr, right_rect.origin, right_rect.image_size, colour, cut);
  if (!right_blobs) return std::nullopt;
  const Blob* r = Partner(left.blob, *right_blobs);
  if (!r) return std::nullopt;
  return Triangulate(left.blob, *r, left.illumination, time_s);
}

}  // namespace kitchensim::perception
