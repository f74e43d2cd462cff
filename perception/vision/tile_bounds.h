#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace kitchensim::perception {

/// The smallest and largest value of a single-channel float image over any rectangle, exactly
/// as cv::minMaxLoc finds them, from each 8 x 8 tile's bounds computed once: whole tiles inside
/// the rectangle are read from their bounds, only the pixels of the tiles cut by its border are
/// visited. For a window of a rectification map (StereoLocalizer::RawWindowFor), asked for
/// every frame.
class TileBounds {
 public:
  TileBounds() = default;
  /// @param image finite values (a rectification map's).
  /// @throws std::invalid_argument unless `image` is a non-empty CV_32FC1 image.
  explicit TileBounds(cv::Mat image);

  /// The bounds over `rect` clipped to the image. @pre the clipped rect is not empty.
  void MinMax(const cv::Rect& rect, double* lo, double* hi) const;

 private:
  static constexpr int kTile = 8;
  cv::Mat image_;
  int tiles_x_ = 0;
  std::vector<float> tile_lo_, tile_hi_;
};

}  // namespace kitchensim::perception
