#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "common/yaml_node.h"
#include "perception/vision/camera_model.h"
#include "sim/render/camera_sensor.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// Horizontal field of view of the default cameras [deg].
inline constexpr double kHeadFovDeg = 60.0;
inline constexpr double kPalmFovDeg = 90.0;

/// A pinhole model with a horizontal field of view, square pixels and the principal point at the
/// image centre ((w - 1) / 2, (h - 1) / 2 in CameraModel's pixel-centre convention).
perception::CameraModel PinholeFromFov(int width_px, int height_px, double fov_deg);

/// The default camera of a name: `head_left` and `head_right` 640x480 at 15 Hz with a 60 deg
/// horizontal field of view, no distortion, good range 0.4 to 1.5 m; `palm` 320x240 at 30 Hz,
/// 90 deg with mild barrel distortion, good range 0.1 to 0.4 m; any other name like a head
/// camera. The mount is the node of the same name.
CameraSpec DefaultCameraSpec(const std::string& name);

/// Reads a scenario's `cameras` map (nullptr when the key is absent): camera name ->
///   mount: node name              default: the camera's name
///   width_px, height_px: int      default 640x480 (palm 320x240)
///   fov_deg: horizontal field of view, or fx, fy, cx, cy [px] (not both)
///   distortion: [k1, k2, p1, p2, k3]  4, 5, 8, 12 or 14 terms in OpenCV's order
///   rate_hz, exposure, read_noise [DN], shot_noise [DN], latency_s
///   good_range_m: [near, far]
/// Every field is optional and overrides DefaultCameraSpec(name). Cameras `head_left`,
/// `head_right` and `palm` exist with their defaults whenever the scene has a node of that name;
/// any camera listed must have its mount in the scene. Result in name order.
/// @throws InputError with file, line and key.
std::vector<CameraSpec> ReadCameraSpecs(const YamlNode* cameras, const Scene& scene);

/// The calibration of a stereo pair from its cameras' world poses: R = R_RL, T = p_RL (so that
/// p_R = R p_L + T, as cv::stereoCalibrate returns).
perception::StereoCameraModel MakeStereoModel(const perception::CameraModel& left,
                                              const perception::CameraModel& right,
                                              const Eigen::Isometry3d& X_WL,
                                              const Eigen::Isometry3d& X_WR);

/// The stereo partner of a camera (`head_left` <-> `head_right`), or nothing.
std::optional<std::string> StereoPartner(const std::string& camera);

}  // namespace kitchensim::sim
