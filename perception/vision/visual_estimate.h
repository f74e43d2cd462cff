#pragma once

#include <Eigen/Core>
#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace kitchensim::perception {

/// The distances at which a camera measures well [m].
struct WorkingRange {
  double near_m = 0.4;
  double far_m = 1.5;

  /// (distance - near) / (far - near): 0 at the near end, 1 at the far end, outside [0, 1] when
  /// the object is closer or farther than the good range.
  double Normalized(double distance_m) const { return (distance_m - near_m) / (far_m - near_m); }
};

/// What the fuzzy quality unit needs to judge one estimate (paper, sec. 4.2: illumination, noise,
/// working range; availability of communication and of a fresh measurement).
struct QualityFeatures {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  double illumination = 0.0;        ///< mean brightness around the object (the whole image
                                    ///< when nothing is detected), [0, 1]
  double illumination_image = 0.0;  ///< mean brightness of the whole image, [0, 1]
  double noise_m = kNaN;  ///< spread of the recent estimates (RMS distance from their mean) once
                          ///< three or more are at hand, else the predicted 1-sigma error
                          ///< sqrt(trace(covariance)) inflated by the stereo row residual [m]
  double range_m = kNaN;  ///< distance from the camera to the object |p_CO| [m]
  double range_normalized = kNaN;  ///< WorkingRange::Normalized(range_m)
  bool link_up = true;             ///< the camera delivers frames
  bool fresh = false;              ///< a detection within the last n frames
  double availability = 0.0;       ///< 1 when link_up and fresh, else 0 (paper, eq. 5)
};

/// One camera's estimate of one object's position at one time.
struct VisualEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  double time_s = 0.0;  ///< when the image(s) were taken
  std::string camera;   ///< the camera or pair, as the caller names it (default: the method)
  std::string object;   ///< e.g. "red_cup"
  bool detected = false;
  Eigen::Vector3d p_CO = Eigen::Vector3d::Constant(kNaN);  ///< object in the camera frame C [m]
                                                           ///< (the left camera for a pair)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Constant(kNaN);  ///< of p_CO, in C [m^2]
  cv::Point2d pixel_px{kNaN, kNaN};    ///< the object's centroid in the (left) raw image [px]
  double disparity_px = kNaN;          ///< stereo: rectified disparity u_L - u_R [px]
  double row_residual_px = kNaN;       ///< stereo: rectified v_L - v_R, 0 for a perfect match [px]
  double apparent_diameter_px = kNaN;  ///< monocular: equal-area diameter, undistorted [px]
  /// The detection's bounding box [px], in the raw image (monocular) or the rectified left image
  /// (stereo); empty when nothing is detected. What a window around the object must hold.
  cv::Rect box_px;
  QualityFeatures features;
};

/// CSV columns of an estimate: time_s, camera, object, detected, x_m, y_m, z_m, var_x_m2,
/// var_y_m2, var_z_m2, u_px, v_px, disparity_px, row_residual_px, apparent_diameter_px,
/// illumination, illumination_image, noise_m, range_m, range_normalized, link_up, fresh,
/// availability.
std::vector<std::string> VisualEstimateCsvHeader();
std::vector<std::string> VisualEstimateCsvFields(const VisualEstimate& estimate);

}  // namespace kitchensim::perception
