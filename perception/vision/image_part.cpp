#include "perception/vision/image_part.h"

#include <algorithm>
#include <limits>

#include "perception/vision/colour_blob_detector.h"

namespace kitchensim::perception {

double ImagePart::InnerEdgeDistance(const cv::Point2d& px) const {
  const cv::Rect r = rect();
  if (!(px.x >= r.x && px.y >= r.y && px.x <= r.x + r.width && px.y <= r.y + r.height)) {
    return -1.0;
  }
  double d = std::numeric_limits<double>::infinity();
  if (r.x > 0) d = std::min(d, px.x - r.x);
  if (r.y > 0) d = std::min(d, px.y - r.y);
  if (r.x + r.width < image_size.width) d = std::min(d, r.x + r.width - px.x);
  if (r.y + r.height < image_size.height) d = std::min(d, r.y + r.height - px.y);
  return d;
}

std::optional<double> ImagePart::MeanBrightness(const cv::Rect& roi) const {
  const cv::Rect clipped = roi & cv::Rect({0, 0}, image_size);
  if (clipped.empty()) return 0.0;  // as MeanBrightness
  if ((clipped & rect()) != clipped) return std::nullopt;
  return perception::MeanBrightness(bgr, clipped - origin);
}

}  // namespace kitchensim::perception
