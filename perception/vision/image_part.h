#pragma once

#include <opencv2/core.hpp>
#include <optional>

namespace kitchensim::perception {

/// A rectangle of a camera image, as a camera that renders a window delivers it: `bgr` holds the
/// image's pixels from `origin` on, in an image of `image_size`. The whole image is the part
/// with origin (0, 0) and the image's size. Pixel coordinates are the image's (CameraModel).
struct ImagePart {
  cv::Mat bgr;             ///< 8-bit BGR, the part's pixels
  cv::Point origin{0, 0};  ///< where the part's pixel (0, 0) lies in the image [px]
  cv::Size image_size;     ///< the whole image's size [px]

  /// The whole image as a part.
  static ImagePart Whole(const cv::Mat& bgr) { return {bgr, {0, 0}, bgr.size()}; }

  cv::Rect rect() const { return {origin, bgr.size()}; }
  bool whole() const { return origin == cv::Point(0, 0) && bgr.size() == image_size; }

  /// How far `px` lies from the nearest edge of the part that is not an edge of the image (what
  /// lies beyond such an edge is unknown) [px]; infinite when every edge is the image's, -1 when
  /// `px` is outside the part.
  double InnerEdgeDistance(const cv::Point2d& px) const;

  /// MeanBrightness over `roi` of the image, clipped to the image (0 when that is empty);
  /// nothing when the clipped roi is not inside the part (the image's value there is unknown).
  std::optional<double> MeanBrightness(const cv::Rect& roi) const;
};

}  // namespace kitchensim::perception
