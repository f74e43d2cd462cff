#include "perception/vision/camera_model.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "common/random.h"
#include "tests/perception/vision/synthetic_images.h"

namespace kitchensim::perception {
namespace {

// Random points in front of the camera whose projection lands inside the image.
std::vector<cv::Point3d> VisiblePoints(const CameraModel& camera, RandomStream& rng, int count) {
  std::vector<cv::Point3d> points;
  while (static_cast<int>(points.size()) < count) {
    const double z = rng.Uniform(0.1, 3.0);
    const cv::Point3d p(z * rng.Uniform(-0.6, 0.6), z * rng.Uniform(-0.45, 0.45), z);
    if (camera.Contains(camera.Project(cv::Vec3d(p.x, p.y, p.z)))) points.push_back(p);
  }
  return points;
}

void ExpectProjectMatchesOpenCv(const CameraModel& camera, std::uint64_t seed) {
  RandomStream rng(seed);
  const std::vector<cv::Point3d> points = VisiblePoints(camera, rng, 500);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.K, camera.dist,
                    expected);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point2d got = camera.Project(cv::Vec3d(points[i].x, points[i].y, points[i].z));
    worst = std::max(worst, cv::norm(got - expected[i]));
  }
  // the issue asks for 0.5 px; the same formula in double precision agrees to round-off
  EXPECT_LT(worst, 0.5);
  EXPECT_LT(worst, 1e-9);
}

TEST(CameraModelTest, ProjectAgreesWithCvProjectPointsWithDistortion) {
  const StereoCameraModel head = testing::HeadStereoModel();
  ExpectProjectMatchesOpenCv(head.left, 1);
  ExpectProjectMatchesOpenCv(head.right, 2);
  ExpectProjectMatchesOpenCv(testing::PalmCameraModel(), 3);
}

TEST(CameraModelTest, DistortionMovesPointsOffTheOpticalAxisOnly) {
  const CameraModel palm = testing::PalmCameraModel();
  const cv::Point2d centre = palm.Project(cv::Vec3d(0, 0, 1));
  EXPECT_NEAR(centre.x, palm.cx(), 1e-12);
  EXPECT_NEAR(centre.y, palm.cy(), 1e-12);
  // barrel distortion (k1 < 0) pulls an off-axis point towards the centre
  CameraModel pinhole = palm;
  pinhole.dist = MakeDistortion({0, 0, 0, 0, 0});
  const cv::Vec3d corner(0.5, 0.4, 1.0);
  EXPECT_LT(cv::norm(palm.Project(corner) - centre), cv::norm(pinhole.Project(corner) - centre));
}

TEST(CameraModelTest, NormalizeInvertsProject) {
  const CameraModel palm = testing::PalmCameraModel();
  RandomStream rng(4);
  for (const cv::Point3d& p : VisiblePoints(palm, rng, 200)) {
    const cv::Point2d n = palm.Normalize(palm.Project(cv::Vec3d(p.x, p.y, p.z)));
    EXPECT_NEAR(n.x, p.x / p.z, 1e-7);
    EXPECT_NEAR(n.y, p.y / p.z, 1e-7);
    const cv::Vec3d bearing = palm.Bearing(palm.Project(cv::Vec3d(p.x, p.y, p.z)));
    EXPECT_NEAR(cv::norm(bearing - cv::normalize(cv::Vec3d(p.x, p.y, p.z))), 0.0, 1e-7);
  }
}

TEST(CameraModelTest, StereoExtrinsicsFollowStereoCalibrateConvention) {
  const StereoCameraModel head = testing::HeadStereoModel();
  // the right camera's centre, seen from the left camera, is where p_R = 0
  const cv::Vec3d p_LR = head.p_LR();
  const cv::Vec3d p_R = head.R * p_LR + head.T;
  EXPECT_NEAR(cv::norm(p_R), 0.0, 1e-12);
  EXPECT_NEAR(p_LR[0], 0.12, 1e-12);
  EXPECT_NEAR(head.Baseline(), cv::norm(cv::Vec3d(0.12, 0.001, -0.0005)), 1e-12);
}

TEST(CameraModelTest, OpenCvsLongerDistortionModelsProjectAsOpenCvDoes) {
  // the terms past k3 are zero unless given, and OpenCV sees only as many as are used
  const auto five = MakeDistortion({-0.1, 0.02, 0.001, -0.002, 0.003});
  for (int i = 5; i < CameraModel::kDistortionTerms; ++i) EXPECT_EQ(five[i], 0.0) << i;
  CameraModel camera;
  camera.K = cv::Matx33d(400, 0, 320, 0, 401, 240, 0, 0, 1);
  camera.width_px = 640;
  camera.height_px = 480;
  camera.dist = five;
  EXPECT_EQ(camera.DistortionTerms(), 5);
  camera.dist[6] = 0.01;  // k5: the rational model
  EXPECT_EQ(camera.DistortionTerms(), 8);
  camera.dist[9] = 0.001;  // s2: thin prism
  EXPECT_EQ(camera.DistortionTerms(), 12);
  camera.dist[13] = 0.002;  // tauY: a tilted sensor
  EXPECT_EQ(camera.DistortionTerms(), 14);
  const std::vector<cv::Point3d> points = {{0.2, -0.1, 1.0}, {-0.3, 0.25, 0.9}};
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.K, camera.dist,
                    expected);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const cv::Point2d px = camera.Project(cv::Vec3d(points[k].x, points[k].y, points[k].z));
    EXPECT_NEAR(px.x, expected[k].x, 1e-9);
    EXPECT_NEAR(px.y, expected[k].y, 1e-9);
    const cv::Vec3d u = cv::normalize(cv::Vec3d(points[k].x, points[k].y, points[k].z));
    EXPECT_LT(cv::norm(camera.Bearing(px) - u), 1e-8);
  }
}

}  // namespace
}  // namespace kitchensim::perception
