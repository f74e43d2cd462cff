#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "control/task/task_model.h"
#include "control/task/task_observation.h"
#include "perception/vision/object_appearance.h"
#include "perception/vision/palm_camera_localizer.h"
#include "perception/vision/quality_monitor.h"
#include "perception/vision/stereo_localizer.h"
#include "sim/robot/robot_drive.h"
#include "sim/sensors/sensor_suite.h"

namespace kitchensim::cli {

/// The perceive stage (DESIGN.md "One control tick"): the sense stage's raw data to the
/// observation the task executive decides on. Each camera resource of the task localises the
/// task's object in its newest frame (a stereo pair by triangulation, one camera by the object's
/// known size), with perception's calibration as OpenCV would read it; its quality monitor
/// completes the quality features (freshness, availability, noise); detections far from where
/// the executive expects the object are another object alike (data association); the
/// occlusion evidence is judged. Joints go to the kinematic model's order. Per-episode state.
class PerceptionStage {
 public:
  /// @throws InputError when a camera resource names a camera the sensors lack.
  /// @param sensors the sense stage, for its cameras (specs and mounts) and their order, and to
  ///        render the rest of a window's frame (its fallback) in the tick it was taken.
  PerceptionStage(const control::TaskModel& model, sim::SensorSuite& sensors,
                  const perception::ObjectAppearance& object, const sim::RobotDrive& drive);
  ~PerceptionStage();

  /// @param sounds the sound events heard this tick. @param expected where the executive expects
  ///        the object it is after (its last tick's view).
  control::TaskObservation Perceive(const sim::SensorSample& sample,
                                    std::vector<control::HeardSound> sounds,
                                    const control::ExpectedObject& expected);

  /// The newest sighting of each resource (camera resources only), indexed like the task's
  /// resources.
  /// A camera that skipped frames (no skill could read them) resumes warm: its skipped slots
  /// went through the quality monitor as slots without a frame, so the measurement aged out of
  /// freshness as through a dropout, the spread restarts after noise_window such slots as after
  /// any gap, and the first rendered frame with a detection is fresh with its own features.
  const std::vector<control::ObjectSighting>& sightings() const { return sightings_; }
  /// The sense stage's camera indices of camera resource `resource` (empty for another kind).
  std::vector<int> CamerasOf(int resource) const;

  /// Render a window, perceive a window: for each camera resource that is read and tracking
  /// (its newest frame detected the object), asks its cameras for the next frame's window
  /// centred on the expected object's projection, out to the last detection's box with its
  /// illumination window, a margin of 3 sigma of its noise and the camera's motion over a tick; a
  /// stereo pair's right camera defers its frame until the left window has found the object, then
  /// renders only the epipolar band (StereoLocalizer::LocateLeftInPart). A camera with latency
  /// renders in full: its fallback could not be rendered in the tick it was taken. Whenever a
  /// window cannot tell what the whole frame would (searching, nothing found, a region or the
  /// illumination window touching an inner edge), the rest of the frame is rendered through the
  /// same path in the same tick and perceived whole: every measurement equals a full frame's,
  /// except features.illumination_image, which a window does not measure (NaN; control reads
  /// illumination, the detection's surroundings, not it). A stereo pair without a window
  /// (searching, or no tracking window) takes its left image whole and defers its right one,
  /// which renders only the epipolar bands of the left image's detections
  /// (StereoLocalizer::LocateInBands: the same estimate as the whole images').
  /// @param read per resource of the task: its measurement may be read next tick.
  /// @param expected where the executive expects the object at its next tick.
  void RequestWindows(const std::vector<char>& read, const control::ExpectedObject& expected);

  /// Frames perceived through windows alone, and frames whose window needed the rest of the
  /// image (fallbacks), over all camera resources.
  long window_frames() const { return window_frames_; }
  long window_fallbacks() const { return window_fallbacks_; }
  /// Windows requested of searching cameras from the cone around a sound's direction.
  long cone_windows() const { return cone_windows_; }
  /// Whole left frames of a stereo pair whose right image was rendered only in the epipolar
  /// bands of the left detections, or not at all (the left had none).
  long partial_rights() const { return partial_rights_; }
  /// CPU time spent rendering on demand while perceiving (windows' rests, right bands) [s]: the
  /// episode profile counts it as rendering, not perception.
  double render_s() const { return render_s_; }

 private:
  struct CameraResource;
  using PixelOf = std::function<std::optional<cv::Point2d>(const Eigen::Vector3d& p_C)>;
  std::optional<cv::Rect> TrackingWindow(const CameraResource& c,
                                         const control::ExpectedObject& expected,
                                         const PixelOf& pixel) const;
  std::optional<cv::Rect> ConeWindow(const CameraResource& c,
                                     const control::ExpectedObject& expected,
                                     const PixelOf& pixel) const;
  void Localise(CameraResource& r, const sim::SensorSample& sample,
                const control::ExpectedObject& expected);
  std::optional<perception::VisualEstimate> LocateInWindows(CameraResource& r,
                                                            sim::CameraFrame& first,
                                                            sim::CameraFrame& second,
                                                            const Eigen::Vector3d& p_C_expected,
                                                            const perception::ColourRange& colour);
  /// The object's colour range for a frame of resource r's (left) camera: a relative one
  /// (ColourRange::value_relative) made absolute against the bright reference of the object's
  /// surroundings where it was last seen while it is tracked; nothing when the frame is a window
  /// that does not hold that region.
  std::optional<perception::ColourRange> FrameColour(const CameraResource& r,
                                                     const sim::CameraFrame& first) const;
  void RenderWhole(int camera, sim::CameraFrame& frame);
  /// The sensors' RenderAgain, its CPU time added to render_s_.
  bool RenderAgain(int camera, sim::CameraFrame* frame, const cv::Rect& rect);

  const control::TaskModel& model_;
  sim::SensorSuite& sensors_;
  const perception::ObjectAppearance& object_;
  const sim::RobotDrive& drive_;
  std::vector<std::unique_ptr<CameraResource>> cameras_;
  std::vector<control::ObjectSighting> sightings_;
  /// per suite camera: the newest delivered frame not yet processed
  std::vector<std::optional<sim::CameraFrame>> latest_;
  /// per suite camera: this tick delivered a skipped (unrendered) frame
  std::vector<bool> skipped_;
  long window_frames_ = 0;
  long window_fallbacks_ = 0;
  long cone_windows_ = 0;
  long partial_rights_ = 0;
  double render_s_ = 0.0;
};

}  // namespace kitchensim::cli
