#pragma once

#include <opencv2/core.hpp>
#include <optional>

#include "perception/vision/camera_model.h"
#include "perception/vision/colour_blob_detector.h"
#include "perception/vision/image_part.h"
#include "perception/vision/visual_estimate.h"

namespace kitchensim::perception {

/// How the object's silhouette relates to its size, for ranging from apparent size.
enum class SilhouetteModel {
  /// A disc facing the camera (a mug, bowl or plate seen from above by the palm camera): its
  /// undistorted image is a circle of diameter f D / z wherever it is in view, so z = f D / d.
  kDisc,
  /// A ball of diameter D: the silhouette's angular radius alpha gives the centre distance
  /// D / (2 sin alpha); exact on the optical axis, slightly short far off it.
  kSphere,
  /// An upright cylinder of diameter D seen from the side or obliquely by a camera whose x axis
  /// is horizontal (a fixed camera looking down at a counter): the silhouette's extent along
  /// the image rows is f D / z at the depth of the axis, whatever the elevation, while its
  /// height and area grow with the view of the side; z = D / w with w the undistorted width.
  kUprightCylinder,
};

struct PalmCameraLocalizerOptions {
  double centroid_sigma_px = 0.5;     ///< 1-sigma centroid noise [px]
  double diameter_sigma_px = 0.7;     ///< 1-sigma noise of the apparent diameter [px]
  double size_relative_sigma = 0.02;  ///< 1-sigma relative uncertainty of the object's size
  SilhouetteModel silhouette = SilhouetteModel::kDisc;
  WorkingRange good_range{0.1, 0.4};  ///< the palm camera approaching a grasp
  DetectorOptions detector;
};

/// Monocular localisation with a known object size: the bearing from the undistorted
/// silhouette's centroid, the range from its apparent size. The silhouette's contour is
/// undistorted point by point, so wide-angle distortion does not bias the range.
///
/// A silhouette cut by the image border gives no estimate: its size would be wrong.
/// p_CO and the covariance are in the camera frame C (OpenCV optical).
class PalmCameraLocalizer {
 public:
  /// @throws InputError (source "<camera calibration>") for an invalid model.
  explicit PalmCameraLocalizer(CameraModel model, PalmCameraLocalizerOptions options = {});

  /// @param image 8-bit BGR of the calibration's size. @param size_m the object's
  ///        characteristic diameter (ObjectAppearance::size_m), > 0.
  /// @param p_C_expected where the object is expected, in the camera frame C [m]: among several
  ///        detections the one nearest its image is taken (default: the largest).
  /// @throws std::invalid_argument on a wrong image size or type or a non-positive size.
  VisualEstimate Locate(const cv::Mat& image, const ColourRange& colour, double size_m,
                        double time_s = 0.0,
                        const std::optional<Eigen::Vector3d>& p_C_expected = std::nullopt) const;

  /// Locate on a part of the image (a camera's window): the same estimate Locate gives on the
  /// whole image, or nothing when the part cannot tell and the whole image is needed: the part
  /// cannot tell which regions are whole (ColourBlobDetector::DetectInPart), no expected
  /// position is given or its pixel is outside the part, nothing is detected, a region nearer
  /// the expected pixel could lie beyond an inner edge of the part, or the illumination window
  /// around the detection reaches beyond the part. A part's estimate has no whole-image
  /// brightness (features.illumination_image is NaN); every other field equals Locate's.
  /// @throws std::invalid_argument as Locate, for a part whose image is not the calibrated size.
  std::optional<VisualEstimate> LocateInPart(const ImagePart& part, const ColourRange& colour,
                                             double size_m, double time_s,
                                             const Eigen::Vector3d& p_C_expected) const;

  const CameraModel& model() const { return model_; }

 private:
  std::optional<VisualEstimate> LocateIn(const ImagePart& part, const ColourRange& colour,
                                         double size_m, double time_s,
                                         const std::optional<Eigen::Vector3d>& p_C_expected) const;

  CameraModel model_;
  PalmCameraLocalizerOptions options_;
  ColourBlobDetector detector_;
};

}  // namespace kitchensim::perception
