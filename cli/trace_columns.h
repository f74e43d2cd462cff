#pragma once

#include <array>
#include <string>

#include "sim/scene/scene.h"

namespace kitchensim::cli {

/// The names of trace.csv's state columns, one definition for the episode that writes them and
/// for `render`, `export` and the plots that read them back.

/// A pose's seven columns: NAME_x_m, NAME_y_m, NAME_z_m (position in the world [m]) and
/// NAME_qw, NAME_qx, NAME_qy, NAME_qz (orientation as a unit quaternion).
std::array<std::string, 7> PoseColumnNames(const std::string& name);

/// A joint's position column: ROBOT_JOINT_position_rad for a revolute or continuous joint,
/// ROBOT_JOINT_position_m for a prismatic one. (`_q` is a resource's quality: see TaskRecorder.)
/// @pre the robot's description has the joint.
std::string JointPositionColumn(const sim::RobotPlacement& robot, const std::string& joint);

}  // namespace kitchensim::cli
