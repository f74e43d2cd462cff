#include "perception/vision/tile_bounds.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "common/random.h"

namespace kitchensim::perception {
namespace {

// The bounds over random rectangles of a rectification map (a distorted camera's, as the head
// pair's) and of noise equal cv::minMaxLoc's exactly, tiles cut by the border or not.
TEST(TileBoundsTest, BoundsOverAnyRectangleAreMinMaxLocs) {
  const cv::Size size(323, 241);  // not a multiple of the tile: partial tiles at two edges
  const cv::Matx33d K(280.0, 0.0, 160.5, 0.0, 281.0, 119.5, 0.0, 0.0, 1.0);
  const cv::Vec<double, 5> distortion(-0.21, 0.05, 0.001, -0.0005, 0.0);
  cv::Mat map_x, map_y;
  cv::initUndistortRectifyMap(K, distortion, cv::Matx33d::eye(), K, size, CV_32FC1, map_x, map_y);
  cv::Mat noise(size, CV_32FC1);
  RandomStream rng(5);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) noise.at<float>(y, x) = rng.Normal(0.0, 1.0);
  }
  for (const cv::Mat& image : {map_x, map_y, noise}) {
    const TileBounds bounds(image);
    for (int i = 0; i < 500; ++i) {
      const int x = static_cast<int>(rng.Uniform(-20, size.width - 1));
      const int y = static_cast<int>(rng.Uniform(-20, size.height - 1));
      const cv::Rect rect(x, y, 1 + static_cast<int>(rng.Uniform(0, size.width)),
                          1 + static_cast<int>(rng.Uniform(0, size.height)));
      const cv::Rect clipped = rect & cv::Rect({0, 0}, size);
      if (clipped.empty()) continue;
      double lo, hi, expected_lo, expected_hi;
      bounds.MinMax(rect, &lo, &hi);
      cv::minMaxLoc(image(clipped), &expected_lo, &expected_hi);
      ASSERT_EQ(lo, expected_lo) << rect;
      ASSERT_EQ(hi, expected_hi) << rect;
    }
  }
  EXPECT_THROW(TileBounds(cv::Mat(4, 4, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace kitchensim::perception
