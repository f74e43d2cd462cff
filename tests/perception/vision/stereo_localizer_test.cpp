#include "perception/vision/stereo_localizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/random.h"
#include "perception/vision/object_appearance.h"
#include "perception/vision/quality_monitor.h"
#include "tests/perception/vision/synthetic_images.h"

namespace kitchensim::perception {
namespace {

using testing::SyntheticImage;
using testing::SyntheticProp;

constexpr double kDisparitySigmaPx = 0.5;
const cv::Vec3b kRed{200, 30, 30};  // the red_cup colour of assets/perception/objects.yaml

// A stereo pair of one ball at p_LO (left camera frame). Disparity noise is injected as an
// independent sub-pixel jitter of the drawn silhouette in each image, N(0, 0.5/sqrt(2)) px in u
// and v, so that u_L - u_R carries N(0, 0.5 px); drawing at 1/4-pixel supersampling with
// anti-aliased edges keeps the centroids sub-pixel accurate.
struct StereoScene {
  StereoScene(const StereoCameraModel& m, const SyntheticImage& l, const SyntheticImage& r)
      : model(m), left_background(l), right_background(r) {}

  const StereoCameraModel& model;
  const SyntheticImage& left_background;
  const SyntheticImage& right_background;
  // buffers reused from frame to frame: a returned pair is valid until the next Capture()
  mutable SyntheticImage left{left_background}, right{right_background};
  mutable cv::Mat left_frame, right_frame;

  std::pair<cv::Mat, cv::Mat> Capture(const cv::Vec3d& p_LO, RandomStream& rng, double light = 1.0,
                                      bool occluded = false) const {
    left = left_background;
    right = right_background;
    const double jitter = kDisparitySigmaPx / std::sqrt(2.0);
    SyntheticProp prop;
    prop.rgb = kRed;
    prop.p_CO = p_LO;
    prop.jitter_px = {rng.Normal(0.0, jitter), rng.Normal(0.0, jitter)};
    left.DrawProp(prop);
    if (occluded) left.DrawOccluder(Box(left.Silhouette(prop), 6.0));
    prop.p_CO = model.R * p_LO + model.T;
    prop.jitter_px = {rng.Normal(0.0, jitter), rng.Normal(0.0, jitter)};
    right.DrawProp(prop);
    if (occluded) right.DrawOccluder(Box(right.Silhouette(prop), 6.0));
    left.Capture(light, 2.0, rng, left_frame);
    right.Capture(light, 2.0, rng, right_frame);
    return {left_frame, right_frame};
  }

  static cv::Rect2d Box(const std::vector<cv::Point2d>& outline, double margin) {
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const cv::Point2d& p : outline) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    return {x0 - margin, y0 - margin, x1 - x0 + 2 * margin, y1 - y0 + 2 * margin};
  }
};

// A placement whose ball lies fully inside both images with a margin.
cv::Vec3d RandomPlacement(const StereoCameraModel& model, RandomStream& rng, double z_lo,
                          double z_hi) {
  for (;;) {
    const double z = rng.Uniform(z_lo, z_hi);
    const cv::Vec3d p(0.06 + z * rng.Uniform(-0.35, 0.35), z * rng.Uniform(-0.28, 0.28), z);
    const double radius_px = model.left.fx() * 0.04 / z;
    auto inside = [&](const CameraModel& camera, const cv::Vec3d& p_C) {
      const cv::Point2d px = camera.Project(p_C);
      const double m = radius_px + 8.0;
      return px.x > m && px.y > m && px.x < camera.width_px - m && px.y < camera.height_px - m;
    };
    if (inside(model.left, p) && inside(model.right, model.R * p + model.T)) return p;
  }
}

class StereoLocalizerTest : public ::testing::Test {
 protected:
  StereoLocalizerTest()
      : model_(testing::HeadStereoModel()),
        texture_rng_(11),
        left_background_(model_.left, texture_rng_),
        right_background_(model_.right, texture_rng_),
        scene_(model_, left_background_, right_background_),
        localizer_(model_, Options()),
        red_(ColourRangeFromRgb(kRed)) {}

  static StereoLocalizerOptions Options() {
    StereoLocalizerOptions options;
    options.disparity_sigma_px = kDisparitySigmaPx;
    return options;
  }

  StereoCameraModel model_;
  RandomStream texture_rng_;
  SyntheticImage left_background_, right_background_;
  StereoScene scene_;
  StereoLocalizer localizer_;
  ColourRange red_;
};

// The acceptance figure: 200 random placements at 0.4-1.5 m, error spread within 1.5x
// the theoretical sigma_z = z^2 sigma_d / (f b), bias at most 1 cm at 1 m.
TEST_F(StereoLocalizerTest, DepthErrorMatchesTheDisparityNoiseModelOver200Placements) {
  RandomStream rng(2026);
  // the jitter is in raw pixels, so the raw focal length goes with it (rectification rescales
  // both alike: sigma_d / f is an angle)
  const double f = model_.left.fx();
  const double b = localizer_.baseline_m();
  constexpr int kPlacements = 200;
  double sum_normalised = 0.0, sum_normalised2 = 0.0, sum_bias_at_1m = 0.0;
  double sum_lateral_normalised2 = 0.0;
  int detected = 0;
  for (int i = 0; i < kPlacements; ++i) {
    const cv::Vec3d p_LO = RandomPlacement(model_, rng, 0.4, 1.5);
    const auto [left, right] = scene_.Capture(p_LO, rng);
    const VisualEstimate e = localizer_.Locate(left, right, red_);
    if (!e.detected) continue;
    ++detected;
    const double z = p_LO[2];
    const double sigma_z = z * z * kDisparitySigmaPx / (f * b);
    // the estimate's own covariance carries the same sigma to first order
    EXPECT_NEAR(std::sqrt(e.covariance(2, 2)), sigma_z, 0.05 * sigma_z);
    const double error_z = e.p_CO.z() - z;
    sum_normalised += error_z / sigma_z;
    sum_normalised2 += (error_z / sigma_z) * (error_z / sigma_z);
    // a disparity bias gives a depth bias growing as z^2: scale each error to what it is at 1 m
    sum_bias_at_1m += error_z / (z * z);
    const double error_x = e.p_CO.x() - p_LO[0];
    sum_lateral_normalised2 += error_x * error_x / e.covariance(0, 0);
  }
  ASSERT_EQ(detected, kPlacements);
  const double mean = sum_normalised / detected;
  const double spread = std::sqrt(sum_normalised2 / detected - mean * mean);
  const double bias_at_1m = sum_bias_at_1m / detected;
  const double lateral_rms = std::sqrt(sum_lateral_normalised2 / detected);
  std::printf(
      "stereo: spread/sigma_z = %.3f, mean/sigma_z = %.3f, bias at 1 m = %.2f mm, "
      "lateral rms/sigma_x = %.3f\n",
      spread, mean, 1000.0 * bias_at_1m, lateral_rms);
  EXPECT_LT(spread, 1.5);
  // the injected jitter alone gives 1.0; far less would mean the noise was not injected
  EXPECT_GT(spread, 0.8);
  EXPECT_LT(std::abs(bias_at_1m), 0.01);
  EXPECT_LT(lateral_rms, 1.5);
}

TEST_F(StereoLocalizerTest, QualityFeaturesDescribeTheEstimate) {
  RandomStream rng(5);
  const cv::Vec3d p_LO(0.05, 0.02, 1.0);
  const auto [left, right] = scene_.Capture(p_LO, rng);
  const VisualEstimate e = localizer_.Locate(left, right, red_, 3.25);
  ASSERT_TRUE(e.detected);
  EXPECT_EQ(e.time_s, 3.25);
  EXPECT_NEAR(e.features.range_m, cv::norm(p_LO), 0.02);
  // good range 0.4-1.5 m: 1.0 m is (1.0 - 0.4) / 1.1 of the way
  EXPECT_NEAR(e.features.range_normalized, (cv::norm(p_LO) - 0.4) / 1.1, 0.02);
  EXPECT_GT(e.features.illumination, 0.2);
  EXPECT_LT(e.features.illumination, 0.8);
  EXPECT_GT(e.features.noise_m, 0.0);
  EXPECT_LT(e.features.noise_m, 0.02);
  EXPECT_NEAR(e.row_residual_px, 0.0, 3.0);
  EXPECT_EQ(e.features.availability, 1.0);
  // the reported pixel is where the ball's centre appears in the raw left image
  const cv::Point2d expected = model_.left.Project(p_LO);
  EXPECT_LT(cv::norm(e.pixel_px - expected), 2.0);
}

TEST_F(StereoLocalizerTest, DimmingLowersIlluminationMonotonicallyAndDetectionSurvives30Percent) {
  const cv::Vec3d p_LO(-0.1, 0.05, 0.9);
  double previous = 2.0;
  for (double light : {1.0, 0.8, 0.6, 0.45, 0.3, 0.2}) {
    RandomStream rng(9);
    const auto [left, right] = scene_.Capture(p_LO, rng, light);
    const VisualEstimate e = localizer_.Locate(left, right, red_);
    EXPECT_LT(e.features.illumination, previous) << "light " << light;
    EXPECT_LT(e.features.illumination_image, previous) << "light " << light;
    previous = e.features.illumination;
    if (light >= 0.3) {
      ASSERT_TRUE(e.detected) << "light " << light;
      // a hue-saturation detector keeps the same pixels, so the position stays put: within
      // 3 sigma_z of the truth (sigma_z = 0.81^2 * 0.5 / (f b) = 5 mm)
      EXPECT_NEAR(e.p_CO.z(), p_LO[2], 0.02) << "light " << light;
    }
  }
}

TEST_F(StereoLocalizerTest, OccludedObjectIsNotDetectedAndAvailabilityDropsWithinOneFrame) {
  VisualQualityMonitor monitor;
  const cv::Vec3d p_LO(0.0, 0.0, 0.8);
  RandomStream rng(21);
  std::vector<double> availability;
  for (int frame = 0; frame < 6; ++frame) {
    const bool occluded = frame >= 3;
    const auto [left, right] = scene_.Capture(p_LO, rng, 1.0, occluded);
    VisualEstimate e = localizer_.Locate(left, right, red_, frame / 15.0);
    EXPECT_EQ(e.detected, !occluded) << "frame " << frame;
    monitor.Update(e, true);
    availability.push_back(e.features.availability);
  }
  EXPECT_EQ(availability, (std::vector<double>{1, 1, 1, 0, 0, 0}));
}

TEST_F(StereoLocalizerTest, ImagesOfTheWrongSizeAreRejected) {
  const cv::Mat small(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(localizer_.Locate(small, small, red_), std::invalid_argument);
}

TEST_F(StereoLocalizerTest, AnotherColourInViewIsIgnored) {
  RandomStream rng(8);
  SyntheticImage left(left_background_), right(right_background_);
  const cv::Vec3d p_red(0.1, 0.0, 1.1), p_blue(-0.15, 0.05, 0.7);
  for (const auto& [p, rgb] : {std::pair{p_red, kRed}, std::pair{p_blue, cv::Vec3b(30, 60, 200)}}) {
    SyntheticProp prop;
    prop.rgb = rgb;
    prop.p_CO = p;
    left.DrawProp(prop);
    prop.p_CO = model_.R * p + model_.T;
    right.DrawProp(prop);
  }
  const VisualEstimate e =
      localizer_.Locate(left.Capture(1.0, 2.0, rng), right.Capture(1.0, 2.0, rng), red_);
  ASSERT_TRUE(e.detected);
  EXPECT_NEAR(e.p_CO.z(), 1.1, 0.02);
  EXPECT_NEAR(e.p_CO.x(), 0.1, 0.01);
}

}  // namespace
}  // namespace kitchensim::perception

namespace kitchensim::perception {
namespace {

// Two estimates alike in every field perception hands to control (illumination_image aside,
// which a window does not measure).
// equal, or both NaN (the fields of an estimate that detected nothing)
#define EXPECT_SAME_VALUE(a, b) \
  EXPECT_TRUE((a) == (b) || (std::isnan(a) && std::isnan(b))) << (a) << " vs " << (b)

void ExpectSameEstimateFields(const VisualEstimate& part, const VisualEstimate& whole) {
  ASSERT_EQ(part.detected, whole.detected);
  for (int i = 0; i < 3; ++i) {
    EXPECT_SAME_VALUE(part.p_CO[i], whole.p_CO[i]);
    for (int j = 0; j < 3; ++j) EXPECT_SAME_VALUE(part.covariance(i, j), whole.covariance(i, j));
  }
  EXPECT_SAME_VALUE(part.disparity_px, whole.disparity_px);
  EXPECT_SAME_VALUE(part.row_residual_px, whole.row_residual_px);
  EXPECT_EQ(part.box_px, whole.box_px);
  EXPECT_SAME_VALUE(part.features.illumination, whole.features.illumination);
  EXPECT_SAME_VALUE(part.features.noise_m, whole.features.noise_m);
  EXPECT_SAME_VALUE(part.features.range_normalized, whole.features.range_normalized);
}

void ExpectSameEstimate(const VisualEstimate& part, const VisualEstimate& whole) {
  ExpectSameEstimateFields(part, whole);
  EXPECT_TRUE(std::isnan(part.features.illumination_image));
}

// Two estimates alike in every field, illumination_image included.
void ExpectIdentical(const VisualEstimate& a, const VisualEstimate& b) {
  ExpectSameEstimateFields(a, b);
  EXPECT_EQ(a.features.illumination_image, b.features.illumination_image);
}

// A whole left image and, of the right, only the epipolar bands of the left detections: the
// whole pair's estimate bit for bit, from a fraction of the right image; nothing of the right
// image when the left one shows nothing; and a band cut by another region of the object's colour
// widens to its columns, then to the whole image, with the estimate still the whole pair's.
TEST_F(StereoLocalizerTest, BandsOfTheRightImageGiveTheWholePairsEstimate) {
  StereoLocalizerOptions options = Options();
  options.min_range_m = 0.25;  // the head pair's: half the near end of its working range
  const StereoLocalizer localizer(model_, options);
  RandomStream rng(78);
  const cv::Size size = model_.left.size();
  const cv::Rect image({0, 0}, size);
  for (int i = 0; i < 30; ++i) {
    const cv::Vec3d p_LO = RandomPlacement(model_, rng, 0.5, 1.4);
    auto [left, right] = scene_.Capture(p_LO, rng);
    // every third placement: a red block across the band's top edge (every sixth: across its
    // right edge, which every taller part of its columns shares)
    int variant = i % 6 == 5 ? 2 : i % 3 == 2 ? 1 : 0;
    const Eigen::Vector3d p_C(p_LO[0], p_LO[1], p_LO[2]);
    if (variant > 0) {
      const cv::Mat left_rect = localizer.Rectify(left, 0);
      const auto sighting = localizer.LocateLeftInPart(ImagePart::Whole(left_rect), red_, p_C);
      ASSERT_TRUE(sighting) << "placement " << i;
      // the band's top edge, or its right edge (when that is not the image's); 24 px across,
      // beyond the few pixels rectification moves it
      const cv::Rect& band = sighting->right_band;
      if (band.br().x > size.width - 16) variant = 1;
      const cv::Point at = variant == 1 ? cv::Point(band.x + band.width / 2, band.y)
                                        : cv::Point(band.br().x, band.y + band.height / 2);
      ASSERT_GT(band.y, 16) << "placement " << i;
      right(cv::Rect(at - cv::Point(12, 12), cv::Size(24, 24)) & image)
          .setTo(cv::Scalar(kRed[2], kRed[1], kRed[0]));
    }
    const VisualEstimate whole = localizer.Locate(left, right, red_, 0.5, p_C);
    ASSERT_TRUE(whole.detected) << "placement " << i;
    std::vector<cv::Rect> asked;
    long pixels = 0;
    const auto right_raw = [&](const cv::Rect& rect) {
      asked.push_back(rect);
      pixels += rect.area();
      return ImagePart{right(rect).clone(), rect.tl(), size};
    };
    const VisualEstimate banded = localizer.LocateInBands(left, right_raw, red_, 0.5, p_C);
    ExpectIdentical(banded, whole);
    ASSERT_FALSE(asked.empty());
    if (variant == 2) {
      // the band, then the whole image: a taller part has the block on its edge too
      ASSERT_EQ(asked.size(), 2u) << "placement " << i;
      EXPECT_EQ(asked.back(), image) << "placement " << i;
    } else if (variant == 1) {
      // the band, then the band grown to the image's top only
      const cv::Rect left_rect_band =
          localizer.LocateLeftInPart(ImagePart::Whole(localizer.Rectify(left, 0)), red_, p_C)
              ->right_band;
      const auto grown =
          StereoLocalizer::Widened(left_rect_band, CutEdges{false, true, false, false}, size);
      ASSERT_TRUE(grown);
      ASSERT_EQ(asked.size(), 2u) << "placement " << i;
      EXPECT_EQ(asked.back(), localizer.RawWindowFor(*grown, 1)) << "placement " << i;
      EXPECT_EQ(asked.back().y, 0) << "placement " << i;
      EXPECT_LT(asked.back().br().y, size.height) << "placement " << i;
    } else {
      // a ball of at most 30 px at 0.5 m: its band is under a third of the image
      ASSERT_EQ(asked.size(), 1u) << "placement " << i;
      EXPECT_LT(pixels, 0.34 * image.area()) << "placement " << i;
    }
  }
  // nothing of the object's colour on the left: the right image is not asked for
  const auto [left, right] = scene_.Capture({0.0, 0.0, 0.8}, rng, 1.0, /*occluded=*/true);
  bool asked = false;
  const auto right_raw = [&](const cv::Rect& rect) {
    asked = true;
    return ImagePart{right(rect).clone(), rect.tl(), size};
  };
  ExpectIdentical(localizer.LocateInBands(left, right_raw, red_, 0.5, std::nullopt),
                  localizer.Locate(left, right, red_, 0.5));
  EXPECT_FALSE(asked);
}

// A band that a region crossed grows past the crossed top or bottom edge to the image's edge;
// across its left or right edge (which taller parts share) or with nothing crossed, only the
// whole image tells.
TEST(StereoLocalizerWidenedTest, GrowsPastTheCrossedTopOrBottomEdgeOnly) {
  const cv::Size size(320, 240);
  const cv::Rect band(40, 100, 90, 50);
  const auto widened = [&](CutEdges cut) { return StereoLocalizer::Widened(band, cut, size); };
  EXPECT_EQ(widened({false, true, false, false}), cv::Rect(40, 0, 90, 150));
  EXPECT_EQ(widened({false, false, false, true}), cv::Rect(40, 100, 90, 140));
  EXPECT_EQ(widened({false, true, false, true}), cv::Rect(40, 0, 90, 240));
  EXPECT_FALSE(widened({true, true, false, false}));
  EXPECT_FALSE(widened({false, false, true, false}));
  EXPECT_FALSE(widened({}));
  // grown already: nothing more to grow
  EXPECT_FALSE(StereoLocalizer::Widened({40, 0, 90, 150}, {false, true, false, false}, size));
}

// Render a window, perceive a window: rectifying a raw window gives the whole rectified image's
// pixels bit for bit, and the two-step windowed localisation (left window, right epipolar band)
// gives the whole pair's estimate exactly, or nothing when its window cuts the ball.
TEST_F(StereoLocalizerTest, WindowsGiveTheWholePairsEstimateOrNothing) {
  RandomStream rng(77);
  const cv::Size size = model_.left.size();
  int windowed = 0, cut = 0;
  for (int i = 0; i < 30; ++i) {
    const cv::Vec3d p_LO = RandomPlacement(model_, rng, 0.5, 1.4);
    const auto [left, right] = scene_.Capture(p_LO, rng);
    const Eigen::Vector3d p_C(p_LO[0], p_LO[1], p_LO[2]);
    const VisualEstimate whole = localizer_.Locate(left, right, red_, 0.0, p_C);
    ASSERT_TRUE(whole.detected);
    // a window about the ball twice its box: enough; one of its box alone cuts the ball's
    // illumination window
    for (const double scale : {2.2, 0.6}) {
      const cv::Point2d px = *localizer_.RectifiedPixel(p_C);
      const double half = scale * std::max(whole.box_px.width, whole.box_px.height);
      const cv::Rect rect =
          cv::Rect(cv::Point(px.x - half, px.y - half), cv::Point(px.x + half, px.y + half)) &
          cv::Rect({0, 0}, size);
      const cv::Rect raw = localizer_.RawWindowFor(rect, 0);
      const ImagePart left_rect =
          localizer_.RectifyPart({left(raw).clone(), raw.tl(), size}, rect, 0);
      const cv::Mat expected = localizer_.Rectify(left, 0)(rect);
      ASSERT_EQ(cv::norm(left_rect.bgr, expected, cv::NORM_INF), 0.0) << "placement " << i;
      const auto sighting = localizer_.LocateLeftInPart(left_rect, red_, p_C);
      if (!sighting) {
        ++cut;
        EXPECT_EQ(scale, 0.6) << "placement " << i;
        continue;
      }
      const cv::Rect band = localizer_.RawWindowFor(sighting->right_band, 1);
      const ImagePart right_rect =
          localizer_.RectifyPart({right(band).clone(), band.tl(), size}, sighting->right_band, 1);
      const auto e = localizer_.LocateRightInPart(*sighting, right_rect, red_, 0.0);
      ASSERT_TRUE(e) << "placement " << i;
      ExpectSameEstimate(*e, whole);
      ++windowed;
    }
  }
  EXPECT_EQ(windowed, 30);
  EXPECT_EQ(cut, 30);
}

}  // namespace
}  // namespace kitchensim::perception
