#include "perception/vision/colour_blob_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/random.h"
#include "perception/vision/object_appearance.h"
#include "tests/perception/vision/synthetic_images.h"

namespace kitchensim::perception {
namespace {

using testing::SyntheticImage;
using testing::SyntheticProp;

// A distortion-free camera: a disc facing it images as a circle centred exactly on the
// projection of the disc's centre, so centroids have exact ground truth.
CameraModel Pinhole() {
  CameraModel camera;
  camera.K = cv::Matx33d(554.0, 0.0, 319.5, 0.0, 554.0, 239.5, 0.0, 0.0, 1.0);
  camera.width_px = 640;
  camera.height_px = 480;
  return camera;
}

ObjectCatalogue DefaultCatalogue() {
  return ObjectCatalogue::Load(std::string(KITCHENSIM_SOURCE_DIR) +
                               "/assets/perception/objects.yaml");
}

// The five default props side by side at 1 m, facing the camera.
struct Tabletop {
  std::vector<SyntheticProp> props;
  cv::Mat Capture(const CameraModel& camera, double light, std::uint64_t seed) const {
    RandomStream rng(seed);
    // a darker counter: the white plate is found as the brightest low-saturation region
    SyntheticImage image(camera, rng, 0.6);
    for (const SyntheticProp& prop : props) image.DrawProp(prop);
    return image.Capture(light, 2.0, rng);
  }
};

Tabletop DefaultTabletop(const ObjectCatalogue& catalogue) {
  Tabletop table;
  const std::vector<cv::Vec3d> positions = {{-0.35, -0.15, 1.0},
                                            {0.0, -0.15, 1.0},
                                            {0.3, -0.15, 1.0},
                                            {-0.2, 0.18, 1.0},
                                            {0.22, 0.18, 1.0}};
  for (std::size_t i = 0; i < catalogue.objects().size(); ++i) {
    SyntheticProp prop;
    prop.shape = SyntheticProp::Shape::kDisc;
    prop.p_CO = positions[i];
    prop.diameter_m = catalogue.objects()[i].size_m;
    prop.rgb = catalogue.objects()[i].rgb;
    table.props.push_back(prop);
  }
  return table;
}

TEST(ColourBlobDetectorTest, FindsEachDefaultPropAndOnlyIt) {
  const ObjectCatalogue catalogue = DefaultCatalogue();
  ASSERT_EQ(catalogue.objects().size(), 5u);
  const CameraModel camera = Pinhole();
  const Tabletop table = DefaultTabletop(catalogue);
  const ColourBlobDetector detector;
  for (double light : {1.0, 0.3}) {
    const cv::Mat image = table.Capture(camera, light, 1);
    for (std::size_t i = 0; i < catalogue.objects().size(); ++i) {
      const ObjectAppearance& object = catalogue.objects()[i];
      const std::vector<Blob> blobs = detector.Detect(image, object.colour);
      ASSERT_EQ(blobs.size(), 1u) << object.name << " at light " << light;
      const cv::Point2d expected = camera.Project(table.props[i].p_CO);
      // anti-aliased drawing at 1/4-pixel supersampling: the centroid is sub-pixel accurate
      EXPECT_LT(cv::norm(blobs[0].centroid_px - expected), 0.25) << object.name;
      const double radius_px = 554.0 * 0.5 * object.size_m / 1.0;
      EXPECT_NEAR(blobs[0].area_px, M_PI * radius_px * radius_px,
                  0.04 * M_PI * radius_px * radius_px)
          << object.name;
      // an ellipse's x extent is 2 sqrt(mu20 / m00): the circle's radius
      EXPECT_NEAR(blobs[0].half_extent_px.x, radius_px, 0.5) << object.name;
      EXPECT_GT(blobs[0].solidity, 0.95);
      EXPECT_LT(blobs[0].aspect, 1.1);
    }
  }
}

TEST(ColourBlobDetectorTest, MeanBrightnessFallsWithTheLight) {
  const ObjectCatalogue catalogue = DefaultCatalogue();
  const Tabletop table = DefaultTabletop(catalogue);
  const ColourBlobDetector detector;
  double previous_image = 2.0, previous_blob = 2.0;
  for (double light : {1.0, 0.7, 0.5, 0.3, 0.2}) {
    const cv::Mat image = table.Capture(Pinhole(), light, 2);
    const double image_brightness = MeanBrightness(image);
    const std::vector<Blob> blobs = detector.Detect(image, catalogue.Find("red_cup").colour);
    ASSERT_EQ(blobs.size(), 1u) << light;
    EXPECT_LT(image_brightness, previous_image);
    EXPECT_LT(blobs[0].mean_brightness, previous_blob);
    // brightness is linear in the light level (no clipping here): 0.6 * ~0.5 counter at full light
    EXPECT_NEAR(image_brightness / light, MeanBrightness(table.Capture(Pinhole(), 1.0, 2)), 0.02);
    previous_image = image_brightness;
    previous_blob = blobs[0].mean_brightness;
  }
}

TEST(ColourBlobDetectorTest, ShapeChecksRejectThinAndSmallRegions) {
  RandomStream rng(3);
  SyntheticImage image(Pinhole(), rng);
  cv::Mat bgr = image.Capture(1.0, 0.0, rng);
  const cv::Scalar red(30, 30, 200);
  cv::rectangle(bgr, cv::Rect(50, 50, 200, 6), red, cv::FILLED);  // a thin stripe: aspect 33
  cv::rectangle(bgr, cv::Rect(400, 300, 4, 4), red, cv::FILLED);  // 16 px: noise
  // an L shape: solidity about 0.55
  cv::rectangle(bgr, cv::Rect(300, 100, 60, 15), red, cv::FILLED);
  cv::rectangle(bgr, cv::Rect(300, 100, 15, 60), red, cv::FILLED);
  cv::circle(bgr, cv::Point(500, 400), 20, red, cv::FILLED);  // the one real prop
  const std::vector<Blob> blobs =
      ColourBlobDetector().Detect(bgr, ColourRangeFromRgb({200, 30, 30}));
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].centroid_px.x, 500.0, 0.1);
  EXPECT_NEAR(blobs[0].centroid_px.y, 400.0, 0.1);
}

// A part whose regions all lie inside it finds what the whole image finds there; a region near
// an edge of the part that is not the image's makes it unable to tell, and the part says which
// edges, so that a caller widens it only there.
TEST(ColourBlobDetectorTest, APartSaysWhichOfItsInnerEdgesARegionCrosses) {
  RandomStream rng(5);
  SyntheticImage image(Pinhole(), rng);
  cv::Mat bgr = image.Capture(1.0, 0.0, rng);
  const cv::Scalar red(30, 30, 200);
  cv::circle(bgr, cv::Point(300, 200), 20, red, cv::FILLED);
  const ColourRange range = ColourRangeFromRgb({200, 30, 30});
  const ColourBlobDetector detector;
  const cv::Size size = bgr.size();
  const auto detect = [&](const cv::Rect& part, CutEdges* cut) {
    return detector.DetectInPart(bgr(part).clone(), part.tl(), size, range, cut);
  };
  CutEdges cut;
  const auto inside = detect(cv::Rect(250, 150, 100, 100), &cut);
  ASSERT_TRUE(inside);
  ASSERT_EQ(inside->size(), 1u);
  EXPECT_NEAR((*inside)[0].centroid_px.x, 300.0, 0.1);
  EXPECT_FALSE(cut.any());
  // the disc spans rows 180 .. 220 and columns 280 .. 320; the open radius spares 3 pixels
  const struct {
    cv::Rect part;
    CutEdges expected;
  } cases[] = {
      {cv::Rect(250, 210, 100, 100), {false, true, false, false}},
      {cv::Rect(250, 100, 100, 95), {false, false, false, true}},
      {cv::Rect(310, 150, 100, 100), {true, false, false, false}},
      {cv::Rect(200, 150, 90, 100), {false, false, true, false}},
      {cv::Rect(290, 190, 20, 20), {true, true, true, true}},
      // a part at the image's corner has inner edges only at its right and bottom
      {cv::Rect(0, 0, 340, 240), {false, false, false, false}},
      {cv::Rect(0, 0, 310, 210), {false, false, true, true}},
  };
  for (const auto& c : cases) {
    const auto found = detect(c.part, &cut);
    EXPECT_EQ(found.has_value(), !c.expected.any()) << c.part;
    EXPECT_EQ(cut.left, c.expected.left) << c.part;
    EXPECT_EQ(cut.top, c.expected.top) << c.part;
    EXPECT_EQ(cut.right, c.expected.right) << c.part;
    EXPECT_EQ(cut.bottom, c.expected.bottom) << c.part;
  }
}

// A relative range against the whole image's bright reference is the detector's own relative
// detection, bit for bit.
TEST(ColourBlobDetectorTest, TheWholeImagesReferenceDetectsAsTheRelativeRange) {
  const ObjectCatalogue catalogue = DefaultCatalogue();
  const ColourRange& plate = catalogue.Find("white_plate").colour;
  const cv::Mat image = DefaultTabletop(catalogue).Capture(Pinhole(), 0.3, 4);
  const ColourBlobDetector detector;
  const std::vector<Blob> relative = detector.Detect(image, plate);
  const std::vector<Blob> absolute =
      detector.Detect(image, WithValueReference(plate, BrightReference(image)));
  ASSERT_EQ(relative.size(), 1u);
  ASSERT_EQ(absolute.size(), 1u);
  EXPECT_EQ(relative[0].centroid_px, absolute[0].centroid_px);
  EXPECT_EQ(relative[0].area_px, absolute[0].area_px);
}

// The white plate while tracked: its bright reference from its surroundings (its box and as much
// again around it) finds it in a window as in the whole image, at full and dim light, and as the
// whole image's reference does: the reference is the plate's own highlights either way.
TEST(ColourBlobDetectorTest, ThePlateIsFoundInAWindowAgainstItsSurroundingsReference) {
  const ObjectCatalogue catalogue = DefaultCatalogue();
  const ColourRange& plate = catalogue.Find("white_plate").colour;
  const Tabletop table = DefaultTabletop(catalogue);
  const ColourBlobDetector detector;
  for (double light : {1.0, 0.3}) {
    const cv::Mat image = table.Capture(Pinhole(), light, 5);
    const std::vector<Blob> whole = detector.Detect(image, plate);
    ASSERT_EQ(whole.size(), 1u) << light;
    const cv::Rect& box = whole[0].bbox;
    const cv::Rect surroundings(box.x - box.width / 2, box.y - box.height / 2, 2 * box.width,
                                2 * box.height);
    // a window around the surroundings with the detector's edge band to spare
    const cv::Rect window =
        (surroundings + cv::Size(8, 8) - cv::Point(4, 4)) & cv::Rect(0, 0, image.cols, image.rows);
    const ImagePart part{image(window), window.tl(), image.size()};
    const std::optional<double> reference = BrightReference(part, surroundings);
    ASSERT_TRUE(reference) << light;
    // the window cannot tell a relative range; the same pixels' reference it can
    EXPECT_FALSE(detector.DetectInPart(part.bgr, part.origin, part.image_size, plate));
    EXPECT_EQ(*reference, *BrightReference(ImagePart::Whole(image), surroundings));
    const ColourRange absolute = WithValueReference(plate, *reference);
    const auto in_window = detector.DetectInPart(part.bgr, part.origin, part.image_size, absolute);
    ASSERT_TRUE(in_window) << light;
    const std::vector<Blob> in_image = detector.Detect(image, absolute);
    ASSERT_EQ(in_window->size(), 1u) << light;
    ASSERT_EQ(in_image.size(), 1u) << light;
    EXPECT_EQ((*in_window)[0].centroid_px, in_image[0].centroid_px);
    EXPECT_EQ((*in_window)[0].area_px, in_image[0].area_px);
    // against the whole image's reference: the same plate to within a pixel's rim
    const double rim_px = 2.0 * M_PI * std::sqrt(whole[0].area_px / M_PI);
    EXPECT_LT(cv::norm(in_image[0].centroid_px - whole[0].centroid_px), 0.25) << light;
    EXPECT_NEAR(in_image[0].area_px, whole[0].area_px, rim_px) << light;
    std::printf(
        "light %.1f: reference %.3f (whole image %.3f), area %.0f px (%.0f), centroid "
        "moved %.3f px\n",
        light, *reference, BrightReference(image), in_image[0].area_px, whole[0].area_px,
        cv::norm(in_image[0].centroid_px - whole[0].centroid_px));
  }
}

// A reference region outside the part, or clipped away, is unknown.
TEST(ColourBlobDetectorTest, BrightReferenceNeedsItsRegionInThePart) {
  const cv::Mat image(100, 100, CV_8UC3, cv::Scalar(40, 40, 40));
  const ImagePart part{image(cv::Rect(10, 10, 50, 50)), {10, 10}, image.size()};
  EXPECT_TRUE(BrightReference(part, cv::Rect(20, 20, 10, 10)));
  EXPECT_FALSE(BrightReference(part, cv::Rect(50, 50, 20, 20)));
  EXPECT_FALSE(BrightReference(part, cv::Rect(200, 200, 20, 20)));
  EXPECT_NEAR(*BrightReference(part, cv::Rect(20, 20, 10, 10)), 40.0 / 255.0, 1e-12);
}

// The colour test of a pixel as ColourRange defines it: value max(r, g, b) within the range,
// saturation (max - min) / max, hue in degrees within its interval (wrapping through 0 when
// lo > hi), each computed in float as the detector does.
bool InRange(int b, int g, int r, const ColourRange& range) {
  const int max = std::max({b, g, r}), min = std::min({b, g, r});
  if (max == 0 || max < static_cast<float>(range.value_min * 255.0) - 1e-3f ||
      max > static_cast<float>(range.value_max * 255.0) + 1e-3f) {
    return false;
  }
  const float delta = static_cast<float>(max - min);
  const float saturation = delta / static_cast<float>(max);
  if (saturation < static_cast<float>(range.saturation_min) - 1e-6f ||
      saturation > static_cast<float>(range.saturation_max) + 1e-6f) {
    return false;
  }
  if (range.AnyHue()) return true;
  float hue = 0.0f;
  if (delta > 0.0f) {
    if (max == r) {
      hue = 60.0f * static_cast<float>(g - b) / delta;
      if (hue < 0.0f) hue += 360.0f;
    } else if (max == g) {
      hue = 60.0f * static_cast<float>(b - r) / delta + 120.0f;
    } else {
      hue = 60.0f * static_cast<float>(r - g) / delta + 240.0f;
    }
  }
  const float lo = static_cast<float>(range.hue_lo_deg), hi = static_cast<float>(range.hue_hi_deg);
  return range.hue_lo_deg > range.hue_hi_deg ? (hue >= lo || hue <= hi) : (hue >= lo && hue <= hi);
}

// Every one of the 2^24 colours is in the mask exactly when the definition says so, for the
// green can's range (the task's), the white plate's (any hue, low saturation) and a red one
// whose hue wraps through 0.
TEST(ColourBlobDetectorTest, TheMaskHoldsExactlyTheColoursInRange) {
  DetectorOptions options;
  options.open_radius_px = 0;
  const ColourBlobDetector detector(options);
  cv::Mat all(4096, 4096, CV_8UC3);
  for (int i = 0; i < 1 << 24; ++i) {
    all.at<cv::Vec3b>(i >> 12, i & 4095) = cv::Vec3b(i & 255, (i >> 8) & 255, i >> 16);
  }
  const ObjectCatalogue catalogue = DefaultCatalogue();
  ColourRange plate = WithValueReference(catalogue.Find("white_plate").colour, 0.8);
  for (const ColourRange& range :
       {catalogue.Find("green_can").colour, plate, ColourRangeFromRgb(cv::Vec3b(200, 30, 30))}) {
    const cv::Mat mask = detector.Mask(all, range);
    long wrong = 0, in = 0;
    for (int i = 0; i < 1 << 24; ++i) {
      const bool expected = InRange(i & 255, (i >> 8) & 255, i >> 16, range);
      in += expected;
      wrong += (mask.at<unsigned char>(i >> 12, i & 4095) != 0) != expected;
    }
    EXPECT_EQ(wrong, 0) << in << " colours in range";
    EXPECT_GT(in, 1000);
    // rows whose width is no multiple of 16: the pixels after the last whole group of 16
    cv::Mat odd = all(cv::Rect(7, 0, 37, 2048)).clone();
    const cv::Mat odd_mask = detector.Mask(odd, range);
    for (int y = 0; y < odd.rows; ++y) {
      for (int x = 0; x < odd.cols; ++x) {
        const cv::Vec3b& p = odd.at<cv::Vec3b>(y, x);
        ASSERT_EQ(odd_mask.at<unsigned char>(y, x) != 0, InRange(p[0], p[1], p[2], range));
      }
    }
  }
}

TEST(ColourBlobDetectorTest, RejectsImagesThatAreNotBgr) {
  const cv::Mat grey(10, 10, CV_8U, cv::Scalar(0));
  EXPECT_THROW(ColourBlobDetector().Detect(grey, ColourRange()), std::invalid_argument);
}

}  // namespace
}  // namespace kitchensim::perception
