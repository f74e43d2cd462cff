#include "perception/vision/tile_bounds.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace kitchensim::perception {

TileBounds::TileBounds(cv::Mat image) : image_(std::move(image)) {
  if (image_.empty() || image_.type() != CV_32FC1) {
    throw std::invalid_argument("TileBounds: expected a non-empty single-channel float image");
  }
  tiles_x_ = (image_.cols + kTile - 1) / kTile;
  const int tiles_y = (image_.rows + kTile - 1) / kTile;
  tile_lo_.assign(static_cast<std::size_t>(tiles_x_) * tiles_y,
                  std::numeric_limits<float>::infinity());
  tile_hi_.assign(tile_lo_.size(), -std::numeric_limits<float>::infinity());
  for (int y = 0; y < image_.rows; ++y) {
    const float* row = image_.ptr<float>(y);
    for (int x = 0; x < image_.cols; ++x) {
      const std::size_t t = static_cast<std::size_t>(y / kTile) * tiles_x_ + x / kTile;
      tile_lo_[t] = std::min(tile_lo_[t], row[x]);
      tile_hi_[t] = std::max(tile_hi_[t], row[x]);
    }
  }
}

void TileBounds::MinMax(const cv::Rect& rect, double* lo, double* hi) const {
  const cv::Rect r = rect & cv::Rect(0, 0, image_.cols, image_.rows);
  float min = std::numeric_limits<float>::infinity();
  float max = -std::numeric_limits<float>::infinity();
  // tiles wholly inside r by their bounds, the others' pixels inside r one by one
  const int tx0 = r.x / kTile, tx1 = (r.br().x - 1) / kTile;
  const int ty0 = r.y / kTile, ty1 = (r.br().y - 1) / kTile;
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      const cv::Rect tile(tx * kTile, ty * kTile, kTile, kTile);
      const cv::Rect part = tile & r;
      if (part == (tile & cv::Rect(0, 0, image_.cols, image_.rows))) {
        const std::size_t t = static_cast<std::size_t>(ty) * tiles_x_ + tx;
        min = std::min(min, tile_lo_[t]);
        max = std::max(max, tile_hi_[t]);
        continue;
      }
      for (int y = part.y; y < part.br().y; ++y) {
        const float* row = image_.ptr<float>(y);
        for (int x = part.x; x < part.br().x; ++x) {
          min = std::min(min, row[x]);
          max = std::max(max, row[x]);
        }
      }
    }
  }
  *lo = min;
  *hi = max;
}

}  // namespace kitchensim::perception
