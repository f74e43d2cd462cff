#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "perception/vision/visual_estimate.h"

namespace kitchensim::control {

/// One camera's newest estimate of the task object, mapped into the world by the robot's own
/// kinematics (the camera's pose when the frame was taken).
struct ObjectSighting {
  bool link_up = false;  ///< the camera delivers frames
  /// The camera renders for this resource. False from a frame slot that it skipped because no
  /// skill could read it (TaskExecutive::ReadResources) until it delivers a rendered frame
  /// again: the other fields are then a dark slot's (no detection, the quality monitor's
  /// freshness ageing) and no trace column shows them.
  bool rendering = true;
  /// The camera's newest frame slot: detection, quality features (fresh, availability, noise,
  /// illumination, range) as perception's quality monitor completed them.
  perception::VisualEstimate estimate;
  Eigen::Vector3d p_WO = Eigen::Vector3d::Constant(perception::VisualEstimate::kNaN);  ///< [m]
  /// The share of p_WO's error that the camera's extrinsic calibration leaves: its stated
  /// accuracy [rad] times the range, 1-sigma per axis across the line of sight, the same in
  /// every frame from one pose (no average over frames shrinks it). 0 for a camera calibrated
  /// exactly, NaN without a detection [m].
  double calibration_sigma_m = perception::VisualEstimate::kNaN;
  /// The newest detected position, kept while the camera does not see the object [m].
  Eigen::Vector3d p_WO_last = Eigen::Vector3d::Constant(perception::VisualEstimate::kNaN);
  /// Time of the newest frame that detected the object (-inf before any) [s].
  double last_detection_s = -1e300;
  /// Frames in a row without a detection while the link was up (occlusion evidence).
  int missed_frames = 0;
  /// Once-seen: the camera has detected the object at least once in the current approach.
  bool seen = false;
  /// The working-range position of the last detection (QualityFeatures::range_normalized): an
  /// object lost below the near end (< 0) is too close to see, not occluded.
  double last_range_normalized = perception::VisualEstimate::kNaN;
  /// The last detected position projects into the newest frame's image, in front of the camera:
  /// the camera points where the object was. A camera that looks elsewhere (the head turned to
  /// a sound) has not lost the object to an occluder.
  bool expected_in_view = false;
  /// Evidence of an occlusion: the camera works, saw the object and still points where it was,
  /// but has missed it in its last frames (TaskResource::occlusion_frames), and it was not lost
  /// below the near end of the working range (too close to see is no occlusion).
  bool occluded = false;
};

/// Evidence of an occlusion in a sighting: the camera works, has seen the object and still points
/// where it was, but has missed it in at least `frames` frames in a row, and it was not lost below
/// the near end of the working range (too close to see is no occlusion).
inline bool OcclusionEvidence(const ObjectSighting& s, int frames) {
  return s.link_up && s.seen && s.expected_in_view && s.missed_frames >= frames &&
         !(s.last_range_normalized < 0.0);
}

/// A sound event as the listening process receives it: first an early report at its onset (the
/// class from its first tens of milliseconds), then the final report when it has ended (the
/// class from the whole event), both with the event's id.
struct HeardSound {
  int id = -1;              ///< the event; a report with a known id refines that event
  bool final = true;        ///< false for the early report
  double time_s = 0.0;      ///< onset [s]
  std::string sound_class;  ///< impact | alarm | unknown
  double confidence = 0.0;
  Eigen::Vector3d u_W = Eigen::Vector3d::UnitX();  ///< estimated direction from the array
  Eigen::Vector3d p_WM = Eigen::Vector3d::Zero();  ///< the array's position then [m]
  double snr_db = 0.0;
  double peak_sharpness = 0.0;
};

/// Everything the task executive knows at one control tick: proprioception, the estimates of
/// perception and the sounds heard. Plain data, no simulator types: a real robot fills it the
/// same way.
struct TaskObservation {
  double time_s = 0.0;
  Eigen::VectorXd q;  ///< joint positions in the kinematic model's order [rad or m]
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< the robot base in the world
  /// The newest sighting of each camera resource, indexed like the task's resources
  /// (TaskResources); entries of other kinds stay default.
  std::vector<ObjectSighting> sightings;
  std::vector<HeardSound> sounds;  ///< completed this tick
  bool microphones_up = true;
  double gripper_width_m = 0.0;
  double pad_force_N = 0.0;  ///< the smaller of the two pads' normal forces
  double pad_touch_N = 0.0;  ///< the larger of the two: one pad touching anything [N]
  double slip_mps = 0.0;     ///< the larger of the two pads' slip speeds
  /// Where the object between the pads sits by their tactile arrays (the midpoint of their
  /// centres of pressure), world frame; none without arrays or unless both pads feel it.
  std::optional<Eigen::Vector3d> p_W_pressure;
  double pressure_accuracy_m = 0.0;  ///< its 1-sigma error per axis [m]
  /// Where the pad pressed hardest feels its contact (its array's centre of pressure), world
  /// frame; none without arrays or contact.
  std::optional<Eigen::Vector3d> p_W_touch;
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< wrist force on the tool, world frame [N]
  bool force_torque_up = true;
};

/// What the executive commands for the next tick, in the kinematic model's joint order.
struct TaskCommand {
  Eigen::VectorXd q;  ///< joint position targets [rad or m]
  Eigen::VectorXd v;  ///< feed-forward joint velocities [rad/s or m/s]
  double gripper_width_m = 0.08;
  double gripper_force_N = 40.0;
  double gripper_speed_mps = 0.05;  ///< how fast the opening may change
};

}  // namespace kitchensim::control
