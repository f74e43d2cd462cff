#include "sim/render/camera_rays.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <vector>

#include "sim/render/camera_config.h"

namespace kitchensim::sim {
namespace {

// 101 x 75: the last column and row of tiles lie across the image's edge
perception::CameraModel DistortedOddSizedCamera() {
  perception::CameraModel m = PinholeFromFov(101, 75, 70.0);
  m.K(1, 1) = 0.98 * m.K(0, 0);
  m.K(0, 2) += 1.5;
  m.dist = perception::MakeDistortion({-0.12, 0.03, 0.002, -0.0015, -0.004});
  return m;
}

TEST(CameraRaysTest, EveryPixelsRayProjectsBackOntoThePixel) {
  const perception::CameraModel model = DistortedOddSizedCamera();
  const CameraRays rays(model);
  ASSERT_EQ(rays.pixel_count(), 101L * 75L);
  std::vector<cv::Point3d> d_C;
  for (int v = 0; v < 75; ++v) {
    for (int u = 0; u < 101; ++u) {
      const Eigen::Vector3f d = rays.d_C(u, v);
      ASSERT_EQ(d.z(), 1.0f);
      d_C.emplace_back(d.x(), d.y(), d.z());
    }
  }
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(d_C, cv::Vec3d::zeros(), cv::Vec3d::zeros(), model.K,
                    model.DistortionCoefficients(), pixels);
  // the bearings are undistorted to 1e-12 and stored as floats (1e-7 relative): f times that is
  // 1e-4 px at most here
  for (int v = 0; v < 75; ++v) {
    for (int u = 0; u < 101; ++u) {
      const cv::Point2d& p = pixels[static_cast<std::size_t>(v) * 101 + u];
      EXPECT_NEAR(p.x, u, 1e-3) << u << "," << v;
      EXPECT_NEAR(p.y, v, 1e-3) << u << "," << v;
    }
  }
}

TEST(CameraRaysTest, ATileHoldsItsPixelsRaysAndZeroBeyondTheImage) {
  const CameraRays rays(DistortedOddSizedCamera());
  constexpr int kTile = CameraRays::kTile;
  int beyond = 0;
  for (int v0 = 0; v0 < 75; v0 += kTile) {
    for (int u0 = 0; u0 < 101; u0 += kTile) {
      const float* t = rays.Tile(u0, v0);
      for (int lane = 0; lane < kTile * kTile; ++lane) {
        const int u = u0 + lane % kTile, v = v0 + lane / kTile;
        const float x = t[lane], y = t[kTile * kTile + lane];
        if (u < 101 && v < 75) {
          EXPECT_EQ(x, rays.d_C(u, v).x()) << u << "," << v;
          EXPECT_EQ(y, rays.d_C(u, v).y()) << u << "," << v;
        } else {
          ++beyond;
          EXPECT_EQ(x, 0.0f);
          EXPECT_EQ(y, 0.0f);
        }
      }
    }
  }
  // 26 x 19 tiles of 16 lanes hold 7904 lanes for 7575 pixels
  EXPECT_EQ(beyond, 26 * 19 * 16 - 101 * 75);
}

}  // namespace
}  // namespace kitchensim::sim
