#pragma once

#include <string>
#include <vector>

#include "common/yaml_node.h"

namespace kitchensim::control {

/// What a resource of eq. (5) is on the robot: the kind decides how its availability and its
/// quality features are measured each tick (TaskExecutive) and how perception serves it.
enum class ResourceKind {
  kCamera,           ///< one camera localising the task object by its known size
  kStereoCamera,     ///< a calibrated pair localising it by triangulation
  kMicrophoneArray,  ///< direction and class of sounds
  kForceTorque,      ///< a wrist force-torque sensor
  kGripper,          ///< the gripper with its tactile pads
  kArm,              ///< the manipulator itself
};
const char* ToString(ResourceKind kind);
bool IsCamera(ResourceKind kind);
/// The silhouette models a camera resource may name, in perception::SilhouetteModel's order.
const std::vector<std::string>& SilhouetteNames();

/// One resource of a task, as its task file binds it to the robot's sensors:
///
///     resources:
///       head_stereo_camera: {kind: stereo_camera, sensors: [head_left, head_right]}
///       palm_camera: {kind: camera, sensors: [palm], fresh_frames: 2, occlusion_frames: 2}
///       cell_camera: {kind: camera, sensors: [cell], silhouette: upright_cylinder}
///       microphone_array: {kind: microphone_array, sensors: [head_mics]}
///       wrist_force_torque: {kind: force_torque, sensors: [wrist_ft], noise_n: 0.2,
///                            range_n: 200}
///       gripper: {kind: gripper, sensors: [gripper]}
///       arm: {kind: arm}
///
/// `sensors` are the scenario's sensor names (cameras, the array node, the force-torque frame,
/// the gripper): what faults switch off and what the sense stage samples.
struct TaskResource {
  std::string id;  ///< what skills name in their `resources`
  ResourceKind kind = ResourceKind::kArm;
  std::vector<std::string> sensors;
  /// Cameras: a measurement stays fresh for this many frame slots without a detection (paper,
  /// sec. 4.2: "no new measurement in the last n time steps").
  int fresh_frames = 2;
  /// Cameras: this many frames in a row that miss an object the camera saw and still points at
  /// are evidence of an occlusion.
  int occlusion_frames = 2;
  /// Cameras of one lens: how the object's silhouette gives its range (perception::
  /// SilhouetteModel, in the order of kSilhouetteNames: disc, sphere, upright_cylinder).
  int silhouette = 0;
  /// Force-torque: the 1-sigma noise per axis and the measuring range [N]: the quality features
  /// are the reading's SNR and its saturation.
  double noise_N = 0.2;
  double range_N = 200.0;
  std::string file;
  int line = 0;
};

/// The resources of a task, in file order; their index is the resource index that observations
/// and readings use.
class TaskResources {
 public:
  TaskResources() = default;
  /// @throws InputError (file, line, key) for an unknown kind or key, a wrong sensor count, or a
  ///         duplicate id.
  static TaskResources Read(const YamlNode& node);

  const std::vector<TaskResource>& all() const { return resources_; }
  int size() const { return static_cast<int>(resources_.size()); }
  const TaskResource& operator[](int index) const { return resources_.at(index); }
  /// Index of the resource `id`, -1 when absent.
  int IndexOf(const std::string& id) const;
  std::vector<std::string> ids() const;

 private:
  std::vector<TaskResource> resources_;
};

}  // namespace kitchensim::control
