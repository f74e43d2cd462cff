#include "perception/vision/colour_blob_detector.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace kitchensim::perception {
namespace {

// HSV value of an 8-bit BGR pixel: its largest channel.
inline int Value(const unsigned char* bgr) { return std::max({bgr[0], bgr[1], bgr[2]}); }

// The value below which `fraction` of the pixels lie, in [0, 1].
double ValuePercentile(const cv::Mat& bgr, double fraction) {
  int hist[256] = {0};
  for (int r = 0; r < bgr.rows; ++r) {
    const unsigned char* row = bgr.ptr<unsigned char>(r);
    for (int c = 0; c < bgr.cols; ++c) ++hist[Value(row + 3 * c)];
  }
  const double target = fraction * static_cast<double>(bgr.total());
  double count = 0.0;
  for (int i = 0; i < 256; ++i) {
    count += hist[i];
    if (count >= target) return i / 255.0;
  }
  return 1.0;
}

}  // namespace

double BrightReference(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("BrightReference: expected a non-empty 8-bit 3-channel image");
  }
  return std::max(ValuePercentile(bgr, 0.99), 1.0 / 255.0);
}

std::optional<double> BrightReference(const ImagePart& part, const cv::Rect& roi) {
  const cv::Rect clipped = roi & cv::Rect({0, 0}, part.image_size);
  if (clipped.empty() || (clipped & part.rect()) != clipped) return std::nullopt;
  return BrightReference(part.bgr(clipped - part.origin));
}

cv::Mat ColourBlobDetector::Mask(const cv::Mat& bgr, const ColourRange& range) const {
  cv::Mat mask = RangeMask(bgr, range);
  Open(mask);
  return mask;
}

// the in-range pixels, before the opening
cv::Mat ColourBlobDetector::RangeMask(const cv::Mat& bgr, const ColourRange& range) const {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("ColourBlobDetector: expected an 8-bit 3-channel image");
  }
  const ColourRange absolute =
      range.value_relative ? WithValueReference(range, BrightReference(bgr)) : range;
  const double v_lo = absolute.value_min, v_hi = absolute.value_max;
  // one pass over the 8-bit pixels with hue in degrees at full precision: OpenCV's 8-bit HSV
  // quantises hue to 2 deg, and a float HSV image costs two large temporaries per frame
  const bool any_hue = range.AnyHue();
  const bool wraps = range.hue_lo_deg > range.hue_hi_deg;
  const float h_lo = static_cast<float>(range.hue_lo_deg);
  const float h_hi = static_cast<float>(range.hue_hi_deg);
  const float s_lo = static_cast<float>(range.saturation_min) - 1e-6f;
  const float s_hi = static_cast<float>(range.saturation_max) + 1e-6f;
  const float value_lo = static_cast<float>(v_lo * 255.0) - 1e-3f;
  const float value_hi = static_cast<float>(v_hi * 255.0) + 1e-3f;
  // the value and saturation tests of a pixel as bounds on max - min for each max: value max in
  // [value_lo, value_hi] and saturation (max - min) / max in [s_lo, s_hi]. Float division is
  // monotone in its dividend, so the bounds give the division's own answers without a division
  // per pixel; a max outside the value range gets an empty interval.
  [[maybe_unused]] const auto passes = [&](int delta, int max) {
    const float saturation = static_cast<float>(delta) / static_cast<float>(max);
    return max >= value_lo && max <= value_hi && max > 0 && saturation >= s_lo &&
           saturation <= s_hi;
  };
  std::array<int, 256> delta_lo, delta_hi;
  delta_lo.fill(256);
  delta_hi.fill(-1);
  for (int max = 1; max < 256; ++max) {
    if (!(max >= value_lo && max <= value_hi)) continue;
    // the first delta at or above s_lo: bisect [0, max + 1)
    int lo = 0, hi = max + 1;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (static_cast<float>(mid) / static_cast<float>(max) >= s_lo) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    delta_lo[max] = lo;
    // the last delta at or below s_hi
    lo = -1, hi = max;
    while (lo < hi) {
      const int mid = (lo + hi + 1) / 2;
      if (static_cast<float>(mid) / static_cast<float>(max) <= s_hi) {
        lo = mid;
      } else {
        hi = mid - 1;
      }
    }
    delta_hi[max] = lo;
  }
  // the value range as integers: a pixel's max passes exactly when it lies in [v_first, v_last]
  int v_first = 256, v_last = -1;
  for (int max = 1; max < 256; ++max) {
    if (max >= value_lo && max <= value_hi) {
      v_first = std::min(v_first, max);
      v_last = max;
    }
  }
  // a coarse test on 16 pixels at a time that every pixel passing the exact one passes: max in
  // the value range and 255 (max - min) >= q max with q = floor(255 s_lo) - 1, one step below
  // 255 s_lo to spare the float division's rounding
  const int q = std::clamp(static_cast<int>(std::floor(255.0f * s_lo)) - 1, 0, 255);
  const auto exact = [&](const unsigned char* in) {
    const int b = in[0], g = in[1], red = in[2];
    const int max = std::max({b, g, red});
    const int d = max - std::min({b, g, red});
    // both bounds at once, without a branch: most pixels fail here
    bool keep = (d >= delta_lo[max]) & (d <= delta_hi[max]);
    assert(keep == passes(d, max));
    if (keep && !any_hue) {
      const float delta = static_cast<float>(d);
      float hue = 0.0f;
      if (delta > 0.0f) {
        if (max == red) {
          hue = 60.0f * static_cast<float>(g - b) / delta;
          if (hue < 0.0f) hue += 360.0f;
        } else if (max == g) {
          hue = 60.0f * static_cast<float>(b - red) / delta + 120.0f;
        } else {
          hue = 60.0f * static_cast<float>(red - g) / delta + 240.0f;
        }
      }
      keep = wraps ? (hue >= h_lo || hue <= h_hi) : (hue >= h_lo && hue <= h_hi);
    }
    return keep;
  };
  constexpr int kLanes = cv::v_uint8x16::nlanes;
  const cv::v_uint8x16 first = cv::v_setall_u8(static_cast<unsigned char>(std::min(v_first, 255)));
  const cv::v_uint8x16 last = cv::v_setall_u8(static_cast<unsigned char>(std::max(v_last, 0)));
  const cv::v_uint16x8 k255 = cv::v_setall_u16(255), kq = cv::v_setall_u16(static_cast<ushort>(q));
  cv::Mat mask(bgr.size(), CV_8U);
  for (int r = 0; r < bgr.rows; ++r) {
    const unsigned char* in = bgr.ptr<unsigned char>(r);
    unsigned char* out = mask.ptr<unsigned char>(r);
    int c = 0;
    if (v_first <= v_last) {
      for (; c + kLanes <= bgr.cols; c += kLanes) {
        cv::v_uint8x16 b, g, red;
        cv::v_load_deinterleave(in + 3 * c, b, g, red);
        const cv::v_uint8x16 max = cv::v_max(b, cv::v_max(g, red));
        const cv::v_uint8x16 d = max - cv::v_min(b, cv::v_min(g, red));
        cv::v_uint16x8 max0, max1, d0, d1;
        cv::v_expand(max, max0, max1);
        cv::v_expand(d, d0, d1);
        const cv::v_uint8x16 saturated =
            cv::v_pack(cv::v_reinterpret_as_u16(d0 * k255 >= kq * max0),
                       cv::v_reinterpret_as_u16(d1 * k255 >= kq * max1));
        const cv::v_uint8x16 candidate = (max >= first) & (max <= last) & saturated;
        if (!cv::v_check_any(candidate)) {
          cv::v_store(out + c, cv::v_setzero_u8());
          continue;
        }
        for (int i = 0; i < kLanes; ++i) out[c + i] = exact(in + 3 * (c + i)) ? 255 : 0;
      }
    }
    for (; c < bgr.cols; ++c) out[c] = exact(in + 3 * c) ? 255 : 0;
  }
  return mask;
}

void ColourBlobDetector::Open(cv::Mat& mask) const {
  if (options_.open_radius_px > 0) {
    const int size = 2 * options_.open_radius_px + 1;
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size));
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
  }
}

std::vector<Blob> ColourBlobDetector::Detect(const cv::Mat& bgr, const ColourRange& range) const {
  return Regions(bgr, Mask(bgr, range), {0, 0}, bgr.size());
}

std::optional<std::vector<Blob>> ColourBlobDetector::DetectInPart(const cv::Mat& part,
                                                                  cv::Point origin,
                                                                  cv::Size image_size,
                                                                  const ColourRange& range,
                                                                  CutEdges* cut) const {
  if (cut) *cut = CutEdges{};
  if (range.value_relative) return std::nullopt;
  cv::Mat mask = RangeMask(part, range);
  // an opened pixel depends on the in-range pixels within 2 r of it; a region within 2 r + 1 of
  // an inner edge may reach beyond the part. With none there, every region of the part is a
  // whole region of the image, and the opening inside equals the whole image's.
  const int band = 2 * std::max(0, options_.open_radius_px) + 1;
  const cv::Rect inside(0, 0, mask.cols, mask.rows);
  const auto any_in = [&](cv::Rect r) { return cv::countNonZero(mask(r & inside)) > 0; };
  CutEdges edges;
  edges.left = origin.x > 0 && any_in({0, 0, band, mask.rows});
  edges.top = origin.y > 0 && any_in({0, 0, mask.cols, band});
  edges.right =
      origin.x + mask.cols < image_size.width && any_in({mask.cols - band, 0, band, mask.rows});
  edges.bottom =
      origin.y + mask.rows < image_size.height && any_in({0, mask.rows - band, mask.cols, band});
  if (edges.any()) {
    if (cut) *cut = edges;
    return std::nullopt;
  }
  Open(mask);
  return Regions(part, mask, origin, image_size);
}

// the regions of an opened mask of the part of an image from `origin` on, in image pixels
std::vector<Blob> ColourBlobDetector::Regions(const cv::Mat& bgr, const cv::Mat& mask,
                                              cv::Point origin, cv::Size image_size) const {
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const double max_area = options_.max_area_fraction * static_cast<double>(image_size.area());

  std::vector<Blob> blobs;
  for (int label = 1; label < count; ++label) {
    const double area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < options_.min_area_px || area > max_area) continue;
    const cv::Rect bbox(
        stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
        stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
    const cv::Mat region = (labels(bbox) == label);
    const cv::Rect bbox_image = bbox + origin;

    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, bbox_image.tl());
    if (contours.empty()) continue;
    const auto& contour =
        *std::max_element(contours.begin(), contours.end(),
                          [](const auto& a, const auto& b) { return a.size() < b.size(); });
    std::vector<cv::Point> hull;
    cv::convexHull(contour, hull);
    // contour areas run through pixel centres; half a pixel of rim keeps small blobs comparable
    const double hull_area = cv::contourArea(hull) + 0.5 * cv::arcLength(hull, true) + 1.0;
    const cv::RotatedRect box = cv::minAreaRect(contour);
    const double short_side =
        std::max(1.0, static_cast<double>(std::min(box.size.width, box.size.height)) + 1.0);
    const double long_side = static_cast<double>(std::max(box.size.width, box.size.height)) + 1.0;

    Blob blob;
    const cv::Moments moments = cv::moments(region, true);
    blob.centroid_px = {bbox_image.x + moments.m10 / moments.m00,
                        bbox_image.y + moments.m01 / moments.m00};
    // a pixel is a unit square, not a point: its own variance 1/12 is not the region's spread
    blob.half_extent_px = {2.0 * std::sqrt(std::max(0.0, moments.mu20 / moments.m00 - 1.0 / 12.0)),
                           2.0 * std::sqrt(std::max(0.0, moments.mu02 / moments.m00 - 1.0 / 12.0))};
    blob.bbox = bbox_image;
    blob.area_px = area;
    blob.solidity = std::min(1.0, area / hull_area);
    blob.aspect = long_side / short_side;
    blob.touches_border = bbox_image.x == 0 || bbox_image.y == 0 ||
                          bbox_image.br().x == image_size.width ||
                          bbox_image.br().y == image_size.height;
    if (blob.solidity < options_.min_solidity || blob.aspect > options_.max_aspect) continue;
    cv::Mat hsv_value;
    {
      // HSV value is max(R, G, B)
      std::vector<cv::Mat> channels;
      cv::split(bgr(bbox), channels);
      hsv_value = cv::max(cv::max(channels[0], channels[1]), channels[2]);
    }
    blob.mean_brightness = cv::mean(hsv_value, region)[0] / 255.0;
    blob.contour = contour;
    blobs.push_back(std::move(blob));
  }
  // stable: equal areas keep the labels' raster order, which a part shares with the whole image
  std::stable_sort(blobs.begin(), blobs.end(),
                   [](const Blob& a, const Blob& b) { return a.area_px > b.area_px; });
  return blobs;
}

void OrderByDistanceTo(std::vector<Blob>& blobs, const cv::Point2d& expected_px) {
  std::stable_sort(blobs.begin(), blobs.end(), [&](const Blob& a, const Blob& b) {
    return cv::norm(a.centroid_px - expected_px) < cv::norm(b.centroid_px - expected_px);
  });
}

double MeanBrightness(const cv::Mat& bgr, const cv::Rect& roi) {
  if (bgr.empty()) return 0.0;
  const cv::Rect clipped =
      roi.empty() ? cv::Rect(0, 0, bgr.cols, bgr.rows) : (roi & cv::Rect(0, 0, bgr.cols, bgr.rows));
  if (clipped.empty()) return 0.0;
  const cv::Scalar mean = cv::mean(bgr(clipped));
  // ITU-R BT.601 luma, the weights of cv::COLOR_BGR2GRAY
  return (0.114 * mean[0] + 0.587 * mean[1] + 0.299 * mean[2]) / 255.0;
}

}  // namespace kitchensim::perception
