#pragma once

#include <Eigen/Geometry>

#include "common/yaml_node.h"

namespace kitchensim::sim {

/// Reads a pose written as a map with
///   xyz: [x, y, z]             position [m] (default 0)
/// and at most one of
///   rpy: [roll, pitch, yaw]    [rad], applied as R = Rz(yaw) Ry(pitch) Rx(roll) (URDF order)
///   rpy_deg: [r, p, y]         the same in degrees
///   quat: [w, x, y, z]         a unit quaternion (normalised; rejected when near zero)
/// @throws InputError naming the key on anything else.
Eigen::Isometry3d ReadPose(const YamlNode& node);

/// The rotation for roll, pitch, yaw [rad] in URDF order: Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy);

}  // namespace kitchensim::sim
