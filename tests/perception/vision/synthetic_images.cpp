#include "tests/perception/vision/synthetic_images.h"

#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace kitchensim::perception::testing {
namespace {

constexpr int kSupersample = 4;
constexpr int kRimPoints = 360;

// Points of the prop's outline in 3-D (camera frame) whose projections bound its silhouette.
std::vector<cv::Point3d> Rim(const SyntheticProp& prop) {
  const double r = 0.5 * prop.diameter_m;
  const cv::Vec3d c = prop.p_CO;
  std::vector<cv::Point3d> rim;
  if (prop.shape == SyntheticProp::Shape::kDisc) {
    for (int i = 0; i < kRimPoints; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kRimPoints;
      rim.emplace_back(c[0] + r * std::cos(a), c[1] + r * std::sin(a), c[2]);
    }
    return rim;
  }
  // a sphere's silhouette is the circle where the rays from the camera centre touch it: centre
  // c (1 - r^2/rho^2), radius r sqrt(1 - r^2/rho^2), in the plane perpendicular to c
  const double rho = cv::norm(c);
  const cv::Vec3d axis = c / rho;
  const cv::Vec3d centre = c * (1.0 - r * r / (rho * rho));
  const double radius = r * std::sqrt(1.0 - r * r / (rho * rho));
  cv::Vec3d e1 = axis.cross(cv::Vec3d(0, 1, 0));
  e1 = e1 / cv::norm(e1);
  const cv::Vec3d e2 = axis.cross(e1);
  for (int i = 0; i < kRimPoints; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kRimPoints;
    const cv::Vec3d p = centre + radius * (std::cos(a) * e1 + std::sin(a) * e2);
    rim.emplace_back(p[0], p[1], p[2]);
  }
  return rim;
}

}  // namespace

SyntheticImage::SyntheticImage(const CameraModel& camera, RandomStream& texture_rng,
                               double brightness)
    : camera_(camera), radiance_(camera.height_px, camera.width_px, CV_32FC3) {
  const double phase = texture_rng.Uniform(0.0, 2.0 * std::numbers::pi);
  const double grain_freq = texture_rng.Uniform(0.05, 0.09);
  cv::Mat fine(camera.height_px, camera.width_px, CV_32F);
  for (int v = 0; v < fine.rows; ++v) {
    for (int u = 0; u < fine.cols; ++u)
      fine.at<float>(v, u) = static_cast<float>(texture_rng.Normal(0.0, 0.02));
  }
  cv::GaussianBlur(fine, fine, cv::Size(3, 3), 0.8);
  for (int v = 0; v < radiance_.rows; ++v) {
    for (int u = 0; u < radiance_.cols; ++u) {
      const double gradient = 0.45 + 0.25 * v / radiance_.rows - 0.1 * u / radiance_.cols;
      const double grain =
          0.05 * std::sin(grain_freq * (u + 0.3 * v) + phase + 0.8 * std::sin(0.013 * v));
      const double level =
          brightness * std::clamp(gradient + grain + fine.at<float>(v, u), 0.05, 0.95);
      // beige-grey (saturation about 0.15, hue about 30 deg)
      radiance_.at<cv::Vec3f>(v, u) =
          cv::Vec3f(static_cast<float>(0.85 * level), static_cast<float>(0.93 * level),
                    static_cast<float>(1.0 * level));
    }
  }
}

SyntheticImage::SyntheticImage(const SyntheticImage& other)
    : camera_(other.camera_), radiance_(other.radiance_.clone()) {}

SyntheticImage& SyntheticImage::operator=(const SyntheticImage& other) {
  camera_ = other.camera_;
  other.radiance_.copyTo(radiance_);
  return *this;
}

std::vector<cv::Point2d> SyntheticImage::Silhouette(const SyntheticProp& prop) const {
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(Rim(prop), cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_.K, camera_.dist,
                    pixels);
  for (cv::Point2d& p : pixels) p += prop.jitter_px;
  return pixels;
}

void SyntheticImage::DrawProp(const SyntheticProp& prop) {
  const std::vector<cv::Point2d> outline = Silhouette(prop);
  std::vector<cv::Point2f> outline_f(outline.begin(), outline.end());
  const cv::Rect image_rect(0, 0, radiance_.cols, radiance_.rows);
  const cv::Rect roi =
      (cv::boundingRect(outline_f) + cv::Point(-3, -3) + cv::Size(6, 6)) & image_rect;
  if (roi.empty()) return;

  // coverage at 4x4 supersampling: a supersampled pixel (I, J) has its centre at image
  // coordinate (I + 0.5) / 4 - 0.5, pixel centres being integers as in cv::projectPoints
  constexpr int kShift = 4;
  std::vector<cv::Point> fixed;
  for (const cv::Point2d& p : outline) {
    const double x = ((p.x - roi.x) + 0.5) * kSupersample - 0.5;
    const double y = ((p.y - roi.y) + 0.5) * kSupersample - 0.5;
    fixed.emplace_back(cvRound(x * (1 << kShift)), cvRound(y * (1 << kShift)));
  }
  cv::Mat fine_mask = cv::Mat::zeros(roi.height * kSupersample, roi.width * kSupersample, CV_8U);
  cv::fillPoly(fine_mask, std::vector<std::vector<cv::Point>>{fixed}, cv::Scalar(255), cv::LINE_AA,
               kShift);
  cv::Mat coverage;
  cv::resize(fine_mask, coverage, roi.size(), 0, 0, cv::INTER_AREA);

  // Lambertian shading of a sphere (or a flat disc) lit from above-left, plus ambient
  const cv::Vec3d light = cv::normalize(cv::Vec3d(-0.4, -0.6, -0.7));
  std::vector<cv::Point2f> outline_for_centre(outline.begin(), outline.end());
  cv::Point2f centre;
  float radius = 0.0f;
  cv::minEnclosingCircle(outline_for_centre, centre, radius);
  const cv::Vec3f colour(prop.rgb[2] / 255.0f, prop.rgb[1] / 255.0f, prop.rgb[0] / 255.0f);
  for (int v = 0; v < roi.height; ++v) {
    for (int u = 0; u < roi.width; ++u) {
      const float alpha = coverage.at<unsigned char>(v, u) / 255.0f;
      if (alpha <= 0.0f) continue;
      double shade = 0.8;
      if (prop.shape == SyntheticProp::Shape::kSphere) {
        const double nx = (u + roi.x - centre.x) / radius, ny = (v + roi.y - centre.y) / radius;
        const double nz2 = std::max(0.0, 1.0 - nx * nx - ny * ny);
        const cv::Vec3d n(nx, ny, -std::sqrt(nz2));
        shade = 0.35 + 0.65 * std::max(0.0, n.dot(light));
      }
      cv::Vec3f& pixel = radiance_.at<cv::Vec3f>(v + roi.y, u + roi.x);
      pixel = (1.0f - alpha) * pixel + alpha * static_cast<float>(shade) * colour;
    }
  }
}

void SyntheticImage::DrawOccluder(const cv::Rect2d& box_px, double grey) {
  const cv::Rect box =
      cv::Rect(cvFloor(box_px.x), cvFloor(box_px.y), cvCeil(box_px.width), cvCeil(box_px.height)) &
      cv::Rect(0, 0, radiance_.cols, radiance_.rows);
  radiance_(box).setTo(cv::Scalar(grey, grey, grey));
}

cv::Mat SyntheticImage::Capture(double light, double noise_levels, RandomStream& noise_rng) const {
  cv::Mat out;
  Capture(light, noise_levels, noise_rng, out);
  return out;
}

void SyntheticImage::Capture(double light, double noise_levels, RandomStream& noise_rng,
                             cv::Mat& out) const {
  // OpenCV's generator fills the noise image fast; its seed comes from our stream, so the
  // images stay a function of the test's seed alone
  cv::RNG cv_rng(noise_rng.engine()());
  scratch_.create(radiance_.size(), CV_32FC3);
  cv_rng.fill(scratch_, cv::RNG::NORMAL, cv::Scalar::all(0.0), cv::Scalar::all(noise_levels));
  cv::scaleAdd(radiance_, 255.0 * light, scratch_, scratch_);
  scratch_.convertTo(out, CV_8UC3);  // rounds and saturates to [0, 255]
}

StereoCameraModel HeadStereoModel() {
  StereoCameraModel model;
  model.left.K = cv::Matx33d(554.0, 0.0, 321.3, 0.0, 553.2, 238.1, 0.0, 0.0, 1.0);
  model.left.dist = MakeDistortion({-0.06, 0.03, 0.0004, -0.0003, 0.0});
  model.left.width_px = 640;
  model.left.height_px = 480;
  model.right = model.left;
  model.right.K = cv::Matx33d(556.5, 0.0, 318.2, 0.0, 555.9, 241.4, 0.0, 0.0, 1.0);
  model.right.dist = MakeDistortion({-0.055, 0.025, -0.0002, 0.0005, 0.0});
  cv::Matx33d R;
  cv::Rodrigues(cv::Vec3d(0.004, -0.008, 0.003), R);
  model.R = R;
  // the right camera 0.12 m to the right: p_LR = (0.12, 0.001, -0.0005), T = -R p_LR
  model.T = -(R * cv::Vec3d(0.12, 0.001, -0.0005));
  return model;
}

CameraModel PalmCameraModel() {
  CameraModel model;
  model.K = cv::Matx33d(170.0, 0.0, 159.5, 0.0, 170.0, 119.5, 0.0, 0.0, 1.0);
  model.dist = MakeDistortion({-0.28, 0.09, 0.0, 0.0, -0.012});
  model.width_px = 320;
  model.height_px = 240;
  return model;
}

}  // namespace kitchensim::perception::testing
