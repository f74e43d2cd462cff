#include "perception/vision/palm_camera_localizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/random.h"
#include "perception/vision/object_appearance.h"
#include "tests/perception/vision/synthetic_images.h"

namespace kitchensim::perception {
namespace {

using testing::SyntheticImage;
using testing::SyntheticProp;

constexpr double kCupDiameter = 0.08;  // red_cup in assets/perception/objects.yaml
const cv::Vec3b kRed{200, 30, 30};

class PalmCameraLocalizerTest : public ::testing::Test {
 protected:
  PalmCameraLocalizerTest()
      : model_(testing::PalmCameraModel()),
        texture_rng_(3),
        background_(model_, texture_rng_),
        localizer_(model_),
        red_(ColourRangeFromRgb(kRed)) {}

  // The cup's rim seen from above (a disc facing the camera) at p_CO, with the centroid
  // jitter of the stereo tests (0.35 px per axis).
  cv::Mat Capture(const cv::Vec3d& p_CO, RandomStream& rng, double light = 1.0) const {
    SyntheticImage image(background_);
    SyntheticProp prop;
    prop.shape = SyntheticProp::Shape::kDisc;
    prop.diameter_m = kCupDiameter;
    prop.rgb = kRed;
    prop.p_CO = p_CO;
    prop.jitter_px = {rng.Normal(0.0, 0.35), rng.Normal(0.0, 0.35)};
    image.DrawProp(prop);
    return image.Capture(light, 2.0, rng);
  }

  // A placement at depth z whose disc lies inside the image with a 4 px margin.
  cv::Vec3d Placement(double z, RandomStream& rng) const {
    for (;;) {
      const cv::Vec3d p(z * rng.Uniform(-0.5, 0.5), z * rng.Uniform(-0.4, 0.4), z);
      bool inside = true;
      for (int i = 0; i < 16 && inside; ++i) {
        const double a = 2.0 * M_PI * i / 16;
        const cv::Point2d px = model_.Project(
            p + cv::Vec3d(0.5 * kCupDiameter * std::cos(a), 0.5 * kCupDiameter * std::sin(a), 0));
        inside = px.x > 4 && px.y > 4 && px.x < model_.width_px - 5 && px.y < model_.height_px - 5;
      }
      if (inside) return p;
    }
  }

  CameraModel model_;
  RandomStream texture_rng_;
  SyntheticImage background_;
  PalmCameraLocalizer localizer_;
  ColourRange red_;
};

// The acceptance figure: range error at most 5% between 0.1 and 0.4 m, anywhere in the
// wide-angle view (the contour is undistorted before its size is measured).
TEST_F(PalmCameraLocalizerTest, RangeErrorIsWithin5PercentFrom10To40Centimetres) {
  RandomStream rng(404);
  double worst = 0.0, sum = 0.0, signed_sum = 0.0;
  constexpr int kPlacements = 120;
  for (int i = 0; i < kPlacements; ++i) {
    const double z = 0.1 + 0.3 * i / (kPlacements - 1);
    const cv::Vec3d p_CO = Placement(z, rng);
    const VisualEstimate e = localizer_.Locate(Capture(p_CO, rng), red_, kCupDiameter);
    ASSERT_TRUE(e.detected) << "z " << z;
    const double truth = cv::norm(p_CO);
    const double relative = std::abs(e.features.range_m - truth) / truth;
    worst = std::max(worst, relative);
    sum += relative;
    signed_sum += (e.features.range_m - truth) / truth;
    // the bearing is as good: the position error is also within 5% of the range
    const Eigen::Vector3d p_true(p_CO[0], p_CO[1], p_CO[2]);
    EXPECT_LT((e.p_CO - p_true).norm(), 0.05 * truth) << "z " << z;
  }
  std::printf("palm: range error worst %.2f%%, mean |error| %.2f%%, mean error %.2f%%\n",
              100.0 * worst, 100.0 * sum / kPlacements, 100.0 * signed_sum / kPlacements);
  EXPECT_LT(worst, 0.05);
}

TEST_F(PalmCameraLocalizerTest, CovarianceAndFeaturesScaleWithRange) {
  RandomStream rng(5);
  const VisualEstimate near = localizer_.Locate(Capture({0.0, 0.0, 0.12}, rng), red_, kCupDiameter);
  const VisualEstimate far = localizer_.Locate(Capture({0.0, 0.0, 0.36}, rng), red_, kCupDiameter);
  ASSERT_TRUE(near.detected && far.detected);
  // sigma_z / z grows with the range as the apparent diameter shrinks
  EXPECT_GT(std::sqrt(far.covariance(2, 2)) / 0.36, std::sqrt(near.covariance(2, 2)) / 0.12);
  // good range 0.1-0.4 m
  EXPECT_NEAR(near.features.range_normalized, (0.12 - 0.1) / 0.3, 0.02);
  EXPECT_NEAR(far.features.range_normalized, (0.36 - 0.1) / 0.3, 0.05);
  // apparent size: f D / z = 170 * 0.08 / 0.12 = 113 px
  EXPECT_NEAR(near.apparent_diameter_px, 170.0 * kCupDiameter / 0.12, 3.0);
}

// Two cups alike in view: without a prior the larger (nearer) one; with the expected position of
// the farther one, that one (data association, as the task executive asks for its target).
TEST_F(PalmCameraLocalizerTest, ExpectedPositionPicksAmongObjectsAlike) {
  RandomStream rng(7);
  const cv::Vec3d near_cup(-0.05, 0.0, 0.20), far_cup(0.06, 0.02, 0.30);
  SyntheticImage image(background_);
  for (const cv::Vec3d& p : {near_cup, far_cup}) {
    SyntheticProp prop;
    prop.shape = SyntheticProp::Shape::kDisc;
    prop.diameter_m = kCupDiameter;
    prop.rgb = kRed;
    prop.p_CO = p;
    image.DrawProp(prop);
  }
  const cv::Mat frame = image.Capture(1.0, 2.0, rng);
  const VisualEstimate largest = localizer_.Locate(frame, red_, kCupDiameter);
  ASSERT_TRUE(largest.detected);
  // 5% of range, the localizer's accuracy
  EXPECT_NEAR(largest.p_CO.z(), near_cup[2], 0.05 * near_cup[2]);
  const VisualEstimate expected = localizer_.Locate(
      frame, red_, kCupDiameter, 0.0, Eigen::Vector3d(far_cup[0], far_cup[1], far_cup[2]));
  ASSERT_TRUE(expected.detected);
  EXPECT_NEAR(expected.p_CO.z(), far_cup[2], 0.05 * far_cup[2]);
  EXPECT_NEAR(expected.p_CO.x(), far_cup[0], 0.01);
}

TEST_F(PalmCameraLocalizerTest, CutOffSilhouetteGivesNoEstimate) {
  RandomStream rng(6);
  // the cup half out of the image on the right: its size would be wrong, so no estimate
  const VisualEstimate e = localizer_.Locate(Capture({0.25, 0.0, 0.2}, rng), red_, kCupDiameter);
  EXPECT_FALSE(e.detected);
  EXPECT_EQ(e.features.availability, 0.0);
}

TEST_F(PalmCameraLocalizerTest, DetectsAt30PercentLight) {
  RandomStream rng(7);
  const cv::Vec3d p_CO(0.02, -0.01, 0.25);
  const VisualEstimate e = localizer_.Locate(Capture(p_CO, rng, 0.3), red_, kCupDiameter);
  ASSERT_TRUE(e.detected);
  EXPECT_NEAR(e.features.range_m, cv::norm(p_CO), 0.05 * cv::norm(p_CO));
}

TEST_F(PalmCameraLocalizerTest, SphereModelRangesABall) {
  PalmCameraLocalizerOptions options;
  options.silhouette = SilhouetteModel::kSphere;
  const PalmCameraLocalizer localizer(model_, options);
  RandomStream rng(8);
  for (double z : {0.1, 0.2, 0.4}) {
    SyntheticImage image(background_);
    SyntheticProp ball;
    ball.p_CO = {0.0, 0.0, z};
    ball.diameter_m = kCupDiameter;
    ball.rgb = kRed;
    image.DrawProp(ball);
    const VisualEstimate e = localizer.Locate(image.Capture(1.0, 2.0, rng), red_, kCupDiameter);
    ASSERT_TRUE(e.detected);
    // on the axis the sphere model is exact: r / sin(alpha) with alpha the angular radius
    EXPECT_NEAR(e.features.range_m, z, 0.03 * z) << "z " << z;
  }
}

}  // namespace
}  // namespace kitchensim::perception

namespace kitchensim::perception {
namespace {

// A window of the palm image gives the whole image's estimate exactly where it holds the disc
// with its illumination window, and nothing where it cuts them; a window without the disc finds
// nothing, which is no answer (the whole frame decides).
TEST_F(PalmCameraLocalizerTest, WindowsGiveTheWholeImagesEstimateOrNothing) {
  RandomStream rng(91);
  int same = 0;
  for (int i = 0; i < 40; ++i) {
    const cv::Vec3d p = Placement(rng.Uniform(0.15, 0.35), rng);
    const cv::Mat image = Capture(p, rng);
    const Eigen::Vector3d p_C(p[0], p[1], p[2]);
    const VisualEstimate whole = localizer_.Locate(image, red_, kCupDiameter, 0.0, p_C);
    ASSERT_TRUE(whole.detected);
    const cv::Rect& box = whole.box_px;
    const cv::Rect image_rect({0, 0}, image.size());
    const cv::Point c(box.x + box.width / 2, box.y + box.height / 2);
    const int half = 2 * std::max(box.width, box.height) + 6;
    const cv::Rect around =
        cv::Rect(c - cv::Point(half, half), c + cv::Point(half, half)) & image_rect;
    const auto e = localizer_.LocateInPart({image(around), around.tl(), image.size()}, red_,
                                           kCupDiameter, 0.0, p_C);
    ASSERT_TRUE(e) << "placement " << i;
    EXPECT_EQ(e->p_CO, whole.p_CO);
    EXPECT_EQ(e->covariance, whole.covariance);
    EXPECT_EQ(e->features.illumination, whole.features.illumination);
    EXPECT_EQ(e->features.range_normalized, whole.features.range_normalized);
    EXPECT_TRUE(std::isnan(e->features.illumination_image));
    ++same;
    // the disc's own box: its opening and its illumination window reach beyond
    const cv::Rect tight = box & image_rect;
    EXPECT_FALSE(localizer_.LocateInPart({image(tight), tight.tl(), image.size()}, red_,
                                         kCupDiameter, 0.0, p_C));
  }
  EXPECT_EQ(same, 40);
  // a corner away from the disc: nothing found is no answer
  const cv::Vec3d p(0.0, 0.0, 0.25);
  const cv::Mat image = Capture(p, rng);
  EXPECT_FALSE(localizer_.LocateInPart({image(cv::Rect(0, 0, 40, 40)), {0, 0}, image.size()}, red_,
                                       kCupDiameter, 0.0, Eigen::Vector3d(p[0], p[1], p[2])));
}

}  // namespace
}  // namespace kitchensim::perception
