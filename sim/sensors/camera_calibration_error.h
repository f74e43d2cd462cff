#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "sim/render/camera_sensor.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// A camera's extrinsic calibration error for one episode: the pose X_CA of its actual optical
/// frame A in its calibrated frame C (the mount node), for a calibration of the given accuracy.
///
/// Two rotations, each with its rotation vector drawn from N(0, sigma^2) per axis:
///   - the rig's, about the origin of the mount's parent link P (X_PA = R_rig X_PC ...), drawn
///     from the episode seed and P's name only, so the cameras on one link with the same
///     accuracy move together, off against the robot as a hand-eye calibration leaves them;
///   - the camera's own, about its optical centre (... R_camera), drawn from the episode seed
///     and the mount's name: a stereo pair's error against each other, which cv::stereoCalibrate
///     leaves at hundredths of a degree and which biases depth by z^2 dtheta / baseline.
/// A mount without a parent takes the rig's rotation about its own origin. Identity when both
/// accuracies are 0.
/// @param mount index into scene.nodes()
Eigen::Isometry3d DrawCalibrationError(const Scene& scene, int mount,
                                       const CalibrationAccuracy& accuracy,
                                       std::uint64_t episode_seed);

}  // namespace kitchensim::sim
