#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "perception/vision/camera_model.h"
#include "sim/disturbances/sensor_faults.h"
#include "sim/render/camera_rays.h"
#include "sim/render/renderer.h"
#include "sim/render/sensor_model.h"

namespace kitchensim::sim {

/// The accuracy of a camera's extrinsic calibration, 1-sigma per axis of a rotation [deg].
struct CalibrationAccuracy {
  /// The rig against the robot (a hand-eye calibration): one rotation of every camera on the
  /// mount's parent link together, about the link's origin.
  double rig_deg = 0.0;
  /// This camera against the others on its link (a stereo pair's relative calibration), about
  /// its own optical centre.
  double camera_deg = 0.0;
};

/// A camera as a scenario configures it (model).
struct CameraSpec {
  std::string name;   ///< sensor name, as SensorFaults and the trace know it
  std::string mount;  ///< scene node whose frame is the camera's optical frame C
  perception::CameraModel model;
  double rate_hz = 15.0;    ///< frames are taken at t = k / rate_hz, k = 0, 1, ...
  double exposure = 1.5;    ///< digital numbers per unit radiance, as a fraction of full scale
  double read_noise = 1.0;  ///< read noise, standard deviation [DN] (8-bit digital numbers)
  double shot_noise = 0.3;  ///< shot noise gain: variance [DN^2] = shot_noise * signal [DN]
  double latency_s = 0.0;   ///< a frame taken at t is delivered at t + latency_s
  double good_range_near_m = 0.3;  ///< working range where the camera localises well [m]
  double good_range_far_m = 2.0;
  /// The accuracy of the camera's extrinsic calibration: its actual optical frame A is off its
  /// calibrated frame C (the mount node) by rotations drawn once per episode
  /// (DrawCalibrationError). Perception sees the images of A and knows only C and these
  /// accuracies. 0: a perfect calibration.
  CalibrationAccuracy calibration;
};

/// One frame as a camera delivers it.
struct CameraFrame {
  std::string camera;
  std::uint64_t index = 0;  ///< frame number k (taken at k / rate_hz)
  double time_s = 0.0;      ///< when the frame was taken
  double delivery_time_s = 0.0;
  /// The camera's calibrated pose when taken: its mount's pose, what perception knows.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  /// The pose the image was rendered from: the actual optical frame A, off C by the camera's
  /// calibration error (CameraSpec::calibration). Ground truth: perception must not read it.
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();
  /// False for a skipped frame (FrameRequest::Skip): it went through the timing and fault model
  /// exactly as a rendered frame (it is here because its link was up when taken and at delivery
  /// and it was not dropped), X_WC and the times are set, and bgr, depth_C, ids and window are
  /// empty. A consumer must not read it as an image.
  bool rendered = true;
  /// A deferred frame (FrameRequest::Deferred): not rendered yet, like a skipped one, but the
  /// consumer may render the part it needs in the tick it was delivered
  /// (SensorSuite::RenderAgain), with this frame's pose, light and noise.
  bool deferred = false;
  double light_level = 1.0;  ///< the light level the frame was (or is to be) rendered with
  /// The rectangle of the image that bgr, depth_C and ids cover [px]: the whole image unless a
  /// window was requested. Their pixel (u, v) is the image's pixel (window.x + u, window.y + v),
  /// bit for bit what the full frame has there (noise and distortion included).
  cv::Rect window;
  cv::Mat bgr;      ///< CV_8UC3 in OpenCV's B, G, R order, after exposure, noise, quantisation
  cv::Mat depth_C;  ///< CV_32F ground-truth depth along z_C [m], 0 where nothing is hit
  cv::Mat ids;      ///< CV_32S ground-truth node index per pixel, -1 for nothing
};

/// What a camera does with a frame slot. The timing and fault model (slots at k / rate_hz,
/// drops, link down, latency) is the same for every kind; only what is rendered differs.
struct FrameRequest {
  enum class Kind {
    kFull,      ///< the whole image (the default)
    kWindow,    ///< only `window`, clipped to the image
    kSkip,      ///< nothing rendered: the frame is delivered with rendered = false
    kDeferred,  ///< nothing rendered yet: delivered with rendered = false and deferred = true
  };
  Kind kind = Kind::kFull;
  cv::Rect window;  ///< kWindow: pixel rectangle (x, y, width, height) of the image [px]

  static FrameRequest Full() { return {}; }
  static FrameRequest Window(const cv::Rect& window) { return {Kind::kWindow, window}; }
  static FrameRequest Skip() { return {Kind::kSkip, {}}; }
  static FrameRequest Deferred() { return {Kind::kDeferred, {}}; }
};

/// The noise seed of frame `index` of a camera: a function of the episode seed, the camera's
/// name and the frame number only, so that `kitchensim render` reproduces an episode's frame.
std::uint64_t CameraFrameSeed(std::uint64_t episode_seed, const std::string& camera,
                              std::uint64_t index);

/// One camera of one episode (state): when it is due, what it took, what is in flight.
///
/// A frame is taken at every t_k = k / rate_hz. It is lost when the link is down at t_k or at
/// its delivery, or when SensorFaults drops sample k; otherwise it is delivered at
/// t_k + latency_s. A frame's noise depends only on the episode seed, the camera's name and k.
class CameraSensor {
 public:
  /// @param X_CA the camera's calibration error: its actual optical frame A, which the images
  ///        are rendered from, in its calibrated frame C (the pose Capture is given).
  /// @throws InputError (source "<camera NAME>") for a non-positive rate or a bad model.
  CameraSensor(CameraSpec spec, std::uint64_t episode_seed,
               const Eigen::Isometry3d& X_CA = Eigen::Isometry3d::Identity());

  const CameraSpec& spec() const { return spec_; }
  const CameraRays& rays() const { return rays_; }
  /// Time of the next frame to take [s].
  double next_time_s() const;
  /// True when the next frame is due at or before t_s.
  bool IsDue(double t_s) const { return next_time_s() <= t_s + 1e-9; }

  /// Takes the next frame at calibrated pose X_WC (the renderer must hold the poses of its time;
  /// the image is rendered from X_WC X_CA): renders what
  /// `request` asks unless the link is down or the sample is dropped, and queues it for
  /// delivery. Advances to the next frame either way. Returns true when a frame was queued.
  /// @throws std::invalid_argument for a window that does not overlap the image.
  bool Capture(const Renderer& renderer, const Eigen::Isometry3d& X_WC, double light_level,
               const SensorFaults& faults, const FrameRequest& request = FrameRequest::Full());
  /// Renders the rectangle `window` of `frame`, a frame this camera captured, through the same
  /// path as Capture with the frame's pose, light level and noise seed: the pixels equal a full
  /// frame's there. The renderer must still hold the poses of the frame's capture (the world
  /// has not stepped since). The frame's images, window and `rendered` are replaced; when the
  /// frame already holds a rendered part of `window`, only the rest is rendered (rays_cast
  /// counts those rays alone).
  /// @throws std::invalid_argument for a window that does not overlap the image.
  void RenderAgain(const Renderer& renderer, CameraFrame* frame, const cv::Rect& window);
  /// Frames whose delivery time is at or before t_s, oldest first (frames whose link is down
  /// at delivery are discarded).
  std::vector<CameraFrame> Deliver(double t_s, const SensorFaults& faults);

  std::uint64_t frames_attempted() const { return next_index_; }
  std::uint64_t frames_lost_link() const { return lost_link_; }
  std::uint64_t frames_dropped() const { return dropped_; }
  /// Frames queued without rendering (FrameRequest::Skip).
  std::uint64_t frames_skipped() const { return skipped_; }
  /// Frames rendered again or rendered late (RenderAgain).
  std::uint64_t frames_rendered_again() const { return rendered_again_; }
  /// Primary rays cast for this camera's frames so far (Renderer::Render's counts).
  long rays_cast() const { return rays_cast_; }
  /// Shadow rays cast for those frames (RenderedView::shadow_rays).
  long shadow_rays() const { return shadow_rays_; }

 private:
  CameraSpec spec_;
  CameraRays rays_;
  std::uint64_t episode_seed_;
  Eigen::Isometry3d X_CA_;
  std::uint64_t next_index_ = 0;
  std::uint64_t lost_link_ = 0, dropped_ = 0, skipped_ = 0, rendered_again_ = 0;
  long rays_cast_ = 0;
  long shadow_rays_ = 0;
  std::deque<CameraFrame> in_flight_;
  RenderedView view_;  // reused between frames

  void RenderInto(const Renderer& renderer, CameraFrame* frame, const cv::Rect& window);
};

}  // namespace kitchensim::sim
