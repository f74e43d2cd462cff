#pragma once

// Test images with exact ground truth, drawn with OpenCV until the Embree renderer exists: a
// prop's silhouette is computed from its 3-D model and projected with cv::projectPoints (so
// distortion is included), filled with the prop's colour at 1/4-pixel supersampling with
// anti-aliased edges, shaded, composed over a textured counter, dimmed by a light factor,
// given sensor noise and quantised to 8 bits.

#include <opencv2/core.hpp>

#include "common/random.h"
#include "perception/vision/camera_model.h"

namespace kitchensim::perception::testing {

/// A prop in one camera's frame C.
struct SyntheticProp {
  enum class Shape {
    kSphere,  ///< a ball of diameter `diameter_m` centred at p_CO
    kDisc,    ///< a disc facing the camera (normal along z) centred at p_CO
  };
  Shape shape = Shape::kSphere;
  cv::Vec3d p_CO{0, 0, 1};  ///< [m]
  double diameter_m = 0.08;
  cv::Vec3b rgb{200, 30, 30};
  /// Added to every projected silhouette point [px]: how the tests inject centroid noise.
  cv::Point2d jitter_px{0, 0};
};

/// An image being composed, float BGR in [0, 1] before the light factor.
class SyntheticImage {
 public:
  /// A counter-top background: a brightness gradient, wood-like grain and a fixed fine texture,
  /// of low saturation (a beige-grey) so that it never passes a prop's colour range.
  /// `brightness` scales it (1: a light counter, about 0.3-0.75; 0.6: a darker one).
  SyntheticImage(const CameraModel& camera, RandomStream& texture_rng, double brightness = 1.0);
  /// A deep copy, so that one background serves many placements.
  SyntheticImage(const SyntheticImage& other);
  /// Becomes a copy of `other` reusing this image's buffers (the tests draw hundreds of frames;
  /// fresh multi-megabyte buffers each time cost more than the drawing).
  SyntheticImage& operator=(const SyntheticImage& other);

  /// Draws the prop's exact silhouette with Lambertian shading from a light above-left.
  void DrawProp(const SyntheticProp& prop);
  /// Draws a flat grey rectangle (an occluder in front of everything) [px].
  void DrawOccluder(const cv::Rect2d& box_px, double grey = 0.5);
  /// The prop's silhouette polygon in pixels (cv::projectPoints of its rim).
  std::vector<cv::Point2d> Silhouette(const SyntheticProp& prop) const;

  /// The 8-bit BGR image seen at `light` (1 = full light) with Gaussian read noise of
  /// `noise_levels` grey levels (sigma) per channel.
  cv::Mat Capture(double light, double noise_levels, RandomStream& noise_rng) const;
  /// As above into `out`, reusing its buffer.
  void Capture(double light, double noise_levels, RandomStream& noise_rng, cv::Mat& out) const;

 private:
  CameraModel camera_;
  cv::Mat radiance_;         // CV_32FC3
  mutable cv::Mat scratch_;  // noise and exposure, kept between captures
};

/// A typical head stereo pair: 640x480, f about 554 px (60 deg horizontal field of view), a
/// 0.12 m baseline, mild distortion and a slightly rotated right camera, so that rectification
/// has work to do.
StereoCameraModel HeadStereoModel();
/// A wide-angle palm camera: 320x240, f 170 px (87 deg), strong barrel distortion.
CameraModel PalmCameraModel();

}  // namespace kitchensim::perception::testing
