#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/robot_description.h"
#include "common/yaml_node.h"
#include "sim/sensors/tactile_array_spec.h"

namespace kitchensim::sim {

/// Where a robot's sensors sit on its URDF and what they are: the `sensors` of a scene's robot
/// placement, a file beside the URDF or a map inline. Every name below is a URDF link or joint
/// name; as scene nodes the links carry the robot's prefix. A robot without a sensors entry has
/// no cameras, microphones, force-torque sensor, pads or gripper until a scenario mounts them.
///
///   cameras:                        camera name -> settings (sim/render/camera_config.h); `mount`
///     head_left: {mount: head_left, width_px: 640, ...}   is a link, default the camera's name
///   stereo_pairs: [[head_left, head_right]]               [left, right] camera names
///   microphone_array: {link: head_mics, geometry: head_mics.yaml}   the link whose frame is the
///                                   array frame M, and the array's file (microphone_array.h)
///   force_torque: {link: hand, frame: wrist_ft}           link whose fixed joint to its parent
///                                   measures the wrench, and the link it is expressed in
///   tactile_pads: [left_pad, right_pad]                   links that feel contact
///   tactile_array: {taxels: [5, 8], pitch_m: 0.0034, ...}  the pads' taxel arrays
///                                   (sim/sensors/tactile_array_spec.h); default: no array, the
///                                   pads feel force and slip only
///   gripper: {name: gripper, finger_joints: [left_finger_joint, right_finger_joint]}
///
/// The sensor names faults and task resources use are the camera names, the microphone array's
/// and the force-torque frame's link names, the pads' link names and the gripper's name.
struct RobotSensors {
  std::filesystem::path file;       ///< the file they came from (the scene file if inline)
  std::optional<YamlNode> cameras;  ///< read by ReadCameraSpecs, which knows the scene
  std::vector<std::array<std::string, 2>> stereo_pairs;  ///< {left, right}
  std::string microphone_array;                          ///< its link; empty: none
  std::filesystem::path microphone_geometry;             ///< resolved against the sensors file
  std::string force_torque_link;                         ///< empty: none
  std::string force_torque_frame;
  std::vector<std::string> tactile_pads;
  std::optional<TactileArraySpec> tactile_array;  ///< each pad's; none: force and slip only
  std::string gripper;                            ///< empty: none
  std::vector<std::string> finger_joints;
};

/// Reads a robot's `sensors` entry: a path (resolved against the file that names it) or a map.
/// Every link and joint named must be in `robot`; every stereo camera must be in `cameras`.
/// @throws InputError with file, line and key.
RobotSensors ReadRobotSensors(const YamlNode& entry, const RobotDescription& robot);

}  // namespace kitchensim::sim
