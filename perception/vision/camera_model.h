#pragma once

#include <initializer_list>
#include <opencv2/core.hpp>

namespace kitchensim::perception {

/// A pinhole camera with OpenCV's distortion model, the one definition shared by the renderer
/// (which synthesises images through it) and perception (which interprets them).
///
/// Frame C is OpenCV's optical frame: origin at the centre of projection, z forward along the
/// optical axis, x right, y down in the image. Pixel (0, 0) is the centre of the top-left pixel;
/// u grows to the right, v downwards.
///
/// Distortion is OpenCV's model applied to normalised coordinates (x/z, y/z) before the
/// intrinsics K = [fx 0 cx; 0 fy cy; 0 0 1] (no skew): the plumb-bob terms k1, k2, p1, p2, k3,
/// the rational terms k4, k5, k6, the thin-prism terms s1 to s4 and the sensor tilt tauX, tauY,
/// in OpenCV's order (calib3d's "distortion coefficients of 4, 5, 8, 12 or 14 elements").
/// Unused terms are zero.
struct CameraModel {
  /// OpenCV's largest distortion vector: 14 terms.
  static constexpr int kDistortionTerms = 14;
  cv::Matx33d K = cv::Matx33d::eye();  ///< intrinsics [px]
  /// k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4, tauX, tauY (dimensionless; tilts in rad)
  cv::Vec<double, kDistortionTerms> dist = cv::Vec<double, kDistortionTerms>::all(0.0);
  int width_px = 0;   ///< image width [px]
  int height_px = 0;  ///< image height [px]

  double fx() const { return K(0, 0); }
  double fy() const { return K(1, 1); }
  double cx() const { return K(0, 2); }
  double cy() const { return K(1, 2); }
  cv::Size size() const { return {width_px, height_px}; }
  /// How many of the terms OpenCV needs to see: 5 (plumb bob, also for fewer), 8 (rational),
  /// 12 (thin prism) or 14 (tilted), the fewest that hold every non-zero term.
  int DistortionTerms() const;
  /// The distortion as OpenCV's functions take it: a 1 x DistortionTerms() row (CV_64F).
  cv::Mat DistortionCoefficients() const;

  /// The pixel where a point seen in C appears, distortion included (the same numbers as
  /// cv::projectPoints with zero rvec and tvec). @pre p_CX.z > 0.
  cv::Point2d Project(const cv::Vec3d& p_CX) const;
  /// Normalised undistorted image coordinates (x/z, y/z) of a pixel (inverse of Project, solved
  /// iteratively by cv::undistortPoints).
  cv::Point2d Normalize(const cv::Point2d& pixel) const;
  /// The unit direction in C of the ray through a pixel.
  cv::Vec3d Bearing(const cv::Point2d& pixel) const;
  /// True when the pixel lies inside the image.
  bool Contains(const cv::Point2d& pixel) const;
};

/// OpenCV's distortion vector from its first terms (k1, k2, p1, p2[, k3, ...]), the rest zero.
/// (A braced list assigned to the 14-vector itself would leave the terms past it unset.)
/// @pre at most CameraModel::kDistortionTerms terms.
cv::Vec<double, CameraModel::kDistortionTerms> MakeDistortion(std::initializer_list<double> terms);

/// A calibrated stereo pair. R and T are exactly what cv::stereoCalibrate returns: they map a
/// point from the left camera frame L to the right camera frame R, p_R = R * p_L + T. So R is
/// R_RL and T is p_RL (the left camera's origin seen from the right camera), and for a right
/// camera mounted b metres to the right of the left one, T = (-b, 0, 0).
struct StereoCameraModel {
  CameraModel left;
  CameraModel right;
  cv::Matx33d R = cv::Matx33d::eye();  ///< R_RL
  cv::Vec3d T{0, 0, 0};                ///< p_RL [m]

  /// |T| [m].
  double Baseline() const { return cv::norm(T); }
  /// The right camera's orientation in the left camera frame, R_LR = R^T.
  cv::Matx33d R_LR() const { return R.t(); }
  /// The right camera's origin in the left camera frame, p_LR = -R^T T [m].
  cv::Vec3d p_LR() const { return -(R.t() * T); }
};

}  // namespace kitchensim::perception
