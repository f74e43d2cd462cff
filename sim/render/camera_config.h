#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/yaml_node.h"
#include "perception/vision/camera_model.h"
#include "sim/render/camera_sensor.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// Horizontal field of view of a camera whose settings give none [deg].
inline constexpr double kDefaultFovDeg = 60.0;

/// A pinhole model with a horizontal field of view, square pixels and the principal point at the
/// image centre ((w - 1) / 2, (h - 1) / 2 in CameraModel's pixel-centre convention).
perception::CameraModel PinholeFromFov(int width_px, int height_px, double fov_deg);

/// A camera whose settings give nothing else: 640x480 at 15 Hz with a 60 deg horizontal field
/// of view, no distortion, good range 0.4 to 1.5 m, mounted on the node of its name.
CameraSpec DefaultCameraSpec(const std::string& name);

/// The cameras of an episode: those of the scene's robots' sensors files (robot_sensors.h, their
/// mounts links of that robot), then a scenario's `cameras` map (nullptr when the key is absent)
/// over them, camera name ->
///   mount: node name              default: the camera's name
///   width_px, height_px: int      default 640x480
///   fov_deg: horizontal field of view, or fx, fy, cx, cy [px] (not both)
///   distortion: [k1, k2, p1, p2, k3]  4, 5, 8, 12 or 14 terms in OpenCV's order
///   rate_hz, exposure, read_noise [DN], shot_noise [DN], latency_s
///   good_range_m: [near, far]
///   calibration_error_deg: {rig, camera}  the extrinsic calibration's accuracy, 1-sigma per
///                                         axis [deg] (CalibrationAccuracy)
/// Every field is optional and overrides the robot's settings, or DefaultCameraSpec(name) for a
/// camera the robot has not; any camera listed must have its mount in the scene. Result in name
/// order.
/// @throws InputError with file, line and key.
std::vector<CameraSpec> ReadCameraSpecs(const YamlNode* cameras, const Scene& scene);

/// The calibration of a stereo pair from its cameras' world poses: R = R_RL, T = p_RL (so that
/// p_R = R p_L + T, as cv::stereoCalibrate returns).
perception::StereoCameraModel MakeStereoModel(const perception::CameraModel& left,
                                              const perception::CameraModel& right,
                                              const Eigen::Isometry3d& X_WL,
                                              const Eigen::Isometry3d& X_WR);

/// A stereo pair: {left (reference) camera, right camera}.
using StereoPair = std::array<std::string, 2>;

/// The stereo pairs of an episode: those of the scene's robots' sensors files, then a
/// scenario's `stereo_pairs: [[left, right], ...]` (nullptr when absent), each camera one of
/// `cameras` and in at most one pair.
/// @throws InputError with file, line and key.
std::vector<StereoPair> ReadStereoPairs(const YamlNode* pairs, const Scene& scene,
                                        const std::vector<CameraSpec>& cameras);

/// A camera's place in a stereo pair.
struct StereoSide {
  std::string partner;  ///< the other camera of the pair
  bool left = false;    ///< this camera is the pair's left (reference) camera
};
/// The stereo pair a camera belongs to, or nothing.
std::optional<StereoSide> StereoPartner(const std::vector<StereoPair>& pairs,
                                        const std::string& camera);

}  // namespace kitchensim::sim
