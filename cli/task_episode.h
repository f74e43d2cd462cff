#pragma once

#include <cstdint>

#include "cli/perception_stage.h"
#include "cli/scenario.h"
#include "cli/task_recorder.h"
#include "control/task/task_executive.h"
#include "sim/physics/physics_world.h"
#include "sim/robot/robot_articulation.h"
#include "sim/robot/robot_drive.h"
#include "sim/sensors/sensor_suite.h"

namespace kitchensim::cli {

/// The task of one episode as DESIGN.md's four stages, each owned by its module, and the
/// recorder of its trace columns and events (per-episode state; the scenario and the world must
/// outlive it):
///   sense     sim::SensorSuite: the cameras the task's resources name, joints, gripper, pads,
///             the noisy wrist force-torque sensor, with their faults
///   perceive  PerceptionStage: frames to sightings with quality features, joints to the model
///   decide    control::TaskExecutive: efficiency, guards, decisions, hybrid motions
///   act       sim::RobotDrive: joint motors and the gripper's drive
/// RunEpisode calls them in this order every control tick.
class TaskEpisode {
 public:
  /// @param robot the scene's first robot, already in the world.
  /// @param memory initial memory factors per skill (empty: each skill's configured initial).
  /// @throws InputError when the policy is unknown to the task or a resource names a sensor the
  ///         scenario lacks.
  TaskEpisode(const Scenario& scenario, sim::PhysicsWorld& world, sim::RobotArticulation& robot,
              std::uint64_t seed, const std::string& policy, const std::vector<double>& memory);

  /// Places the robot at its start posture and the object at its start pose (t = 0).
  void Begin();

  /// The sense stage's spec for a scenario's task: the cameras its resources name (in the
  /// scenario's camera order), the force-torque sensor and the microphone array.
  static sim::SensorSuiteSpec SensorsFor(const Scenario& scenario);

  const control::TaskModel& model() const { return model_; }
  sim::SensorSuite& sensors() { return sensors_; }
  sim::RobotDrive& drive() { return drive_; }
  PerceptionStage& perception() { return perception_; }
  control::TaskExecutive& executive() { return executive_; }
  const control::TaskExecutive& executive() const { return executive_; }
  TaskRecorder& recorder() { return recorder_; }
  /// Render on demand: the cameras of the task's camera resources that the executive's next tick
  /// cannot read (TaskExecutive::ReadResources) skip their next frames; their frame slots,
  /// drops, latency and link faults go on unchanged. A camera shared by two resources renders
  /// when either is read. With `windows`, a camera that tracks the object renders only the
  /// window perception needs (PerceptionStage::RequestWindows).
  void RequestFrames(bool windows);
  /// The drive's command from the executive's (the model's joint effort limits).
  sim::DriveCommand DriveCommandOf(const control::TaskCommand& command) const;

 private:
  const Scenario& scenario_;
  const control::TaskModel& model_;
  sim::PhysicsWorld& world_;
  std::uint64_t seed_;
  int object_node_;
  sim::SensorSuite sensors_;
  sim::RobotDrive drive_;
  PerceptionStage perception_;
  control::TaskExecutive executive_;
  TaskRecorder recorder_;
};

}  // namespace kitchensim::cli
