#pragma once

#include <Eigen/Geometry>

#include "common/yaml_node.h"

namespace kitchensim::sim {

/// The largest coordinate a position in a scene or scenario may have [m]: a kitchen is metres
/// across; far beyond it Bullet's and Embree's single-precision geometry loses all resolution.
inline constexpr double kMaxPositionM = 1e4;

/// Reads [x, y, z] in metres, each within kMaxPositionM. @throws InputError otherwise.
Eigen::Vector3d ReadPosition(const YamlNode& node);

/// Reads a pose written as a map with
///   xyz: [x, y, z]             position [m] (default 0), within kMaxPositionM
/// and at most one of
///   rpy: [roll, pitch, yaw]    [rad], applied as R = Rz(yaw) Ry(pitch) Rx(roll) (URDF order),
///                              within +-1000 rad
///   rpy_deg: [r, p, y]         the same in degrees, within +-1e5 deg
///   quat: [w, x, y, z]         a unit quaternion (normalised; rejected when near zero)
/// @throws InputError naming the key on anything else.
Eigen::Isometry3d ReadPose(const YamlNode& node);

/// The rotation for roll, pitch, yaw [rad] in URDF order: Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy);

}  // namespace kitchensim::sim
