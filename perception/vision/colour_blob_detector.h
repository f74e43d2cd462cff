#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "perception/vision/image_part.h"
#include "perception/vision/object_appearance.h"

namespace kitchensim::perception {

/// One connected region of object-coloured pixels. Pixel coordinates as in CameraModel.
struct Blob {
  cv::Point2d centroid_px;  ///< centroid of the region's pixels [px]
  /// Half the horizontal and vertical extent of the ellipse with the region's second moments
  /// (2 sqrt(mu20 / m00), 2 sqrt(mu02 / m00)) [px]: sub-pixel, unlike the bounding box.
  cv::Point2d half_extent_px;
  cv::Rect bbox;                   ///< bounding box [px]
  double area_px = 0.0;            ///< pixel count
  double mean_brightness = 0;      ///< mean HSV value of the region's pixels, [0, 1]
  double solidity = 0.0;           ///< area / convex hull area, (0, 1]
  double aspect = 0.0;             ///< long / short side of the minimum-area rectangle, >= 1
  bool touches_border = false;     ///< the region reaches the image edge (it may be cut off)
  std::vector<cv::Point> contour;  ///< outer contour [px]
};

/// Shape checks that reject speckle, reflections and colour-alike clutter.
struct DetectorOptions {
  double min_area_px = 25.0;       ///< smaller regions are noise
  double max_area_fraction = 0.6;  ///< of the image; larger regions are walls, not props
  double min_solidity = 0.8;       ///< the target props are convex; occlusion makes them less so
  double max_aspect = 3.0;         ///< a cup, bowl, can or box seen from any side
  int open_radius_px = 1;          ///< morphological opening that removes single-pixel noise
};

/// The edges of a part of an image (ColourBlobDetector::DetectInPart) that in-range pixels lie
/// at, so that a region may continue beyond them: where a caller must widen the part.
struct CutEdges {
  bool left = false, top = false, right = false, bottom = false;
  bool any() const { return left || top || right || bottom; }
};

/// Finds object-coloured regions by thresholding hue and saturation, which a change of light
/// level leaves nearly unchanged, then checks each region's shape.
class ColourBlobDetector {
 public:
  explicit ColourBlobDetector(DetectorOptions options = {}) : options_(options) {}

  /// @param bgr 8-bit, 3-channel image (OpenCV's BGR order), any size.
  /// @return regions that pass the shape checks, largest first.
  std::vector<Blob> Detect(const cv::Mat& bgr, const ColourRange& range) const;
  /// Detect on a part of an image: `part` holds the image's pixels from `origin` on, in an image
  /// of `image_size`; the regions are in the image's pixels. It returns exactly what Detect on
  /// the whole image returns for the regions inside the part, or nothing (nullopt) when the part
  /// cannot tell: an in-range pixel lies within 2 open_radius_px + 1 pixels of an edge of the
  /// part that is not the image's edge (a region may continue beyond it, and the opening there
  /// depends on pixels outside), or the range's value is relative (ColourRange::value_relative:
  /// its reference is the whole image's; a caller that knows a reference from part of the image
  /// passes WithValueReference's absolute range). Regions outside the part are not found.
  /// @param cut when the part cannot tell and `cut` is not null: every inner edge with an
  ///        in-range pixel near it (none when the range's value is relative).
  std::optional<std::vector<Blob>> DetectInPart(const cv::Mat& part, cv::Point origin,
                                                cv::Size image_size, const ColourRange& range,
                                                CutEdges* cut = nullptr) const;
  /// The binary mask (CV_8U, 255 = in range) before the shape checks.
  cv::Mat Mask(const cv::Mat& bgr, const ColourRange& range) const;

  const DetectorOptions& options() const { return options_; }

 private:
  DetectorOptions options_;

  cv::Mat RangeMask(const cv::Mat& bgr, const ColourRange& range) const;
  void Open(cv::Mat& mask) const;
  std::vector<Blob> Regions(const cv::Mat& bgr, const cv::Mat& mask, cv::Point origin,
                            cv::Size image_size) const;
};

/// The bright reference of a relative colour range (ColourRange::value_relative): the 99th
/// percentile of the HSV value of an 8-bit BGR image, in [1/255, 1].
double BrightReference(const cv::Mat& bgr);
/// The bright reference of `roi` of the image, clipped to the image; nothing when the clipped
/// roi is empty or not inside the part (the image's pixels there are unknown).
std::optional<double> BrightReference(const ImagePart& part, const cv::Rect& roi);

/// Mean brightness of a region of an 8-bit BGR image in [0, 1] (mean of the grey image / 255);
/// an empty roi means the whole image.
double MeanBrightness(const cv::Mat& bgr, const cv::Rect& roi = cv::Rect());

/// Reorders regions nearest first to the pixel where the object is expected (data association:
/// with several objects alike in view, the one the robot is after). Stable among equals.
void OrderByDistanceTo(std::vector<Blob>& blobs, const cv::Point2d& expected_px);

}  // namespace kitchensim::perception
