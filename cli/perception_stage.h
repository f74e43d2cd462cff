#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "control/task/task_model.h"
#include "control/task/task_observation.h"
#include "perception/vision/object_appearance.h"
#include "perception/vision/palm_camera_localizer.h"
#include "perception/vision/quality_monitor.h"
#include "perception/vision/stereo_localizer.h"
#include "sim/robot/robot_drive.h"
#include "sim/sensors/sensor_suite.h"

namespace kitchensim::cli {

/// The perceive stage (DESIGN.md "One control tick"): the sense stage's raw data to the
/// observation the task executive decides on. Each camera resource of the task localises the
/// task's object in its newest frame (a stereo pair by triangulation, one camera by the object's
/// known size), with perception's calibration as OpenCV would read it; its quality monitor
/// completes the quality features (freshness, availability, noise); detections far from where
/// the executive expects the object are another object alike (data association); the
/// occlusion evidence is judged. Joints go to the kinematic model's order. Per-episode state.
class PerceptionStage {
 public:
  /// @param sensors the sense stage, for its cameras (specs and mounts) and their order.
  /// @throws InputError when a camera resource names a camera the sensors lack.
  PerceptionStage(const control::TaskModel& model, const sim::SensorSuite& sensors,
                  const perception::ObjectAppearance& object, const sim::RobotDrive& drive);
  ~PerceptionStage();

  /// @param sounds the sound events heard this tick. @param expected where the executive expects
  ///        the object it is after (its last tick's view).
  control::TaskObservation Perceive(const sim::SensorSample& sample,
                                    std::vector<control::HeardSound> sounds,
                                    const control::ExpectedObject& expected);

  /// The newest sighting of each resource (camera resources only), indexed like the task's
  /// resources.
  const std::vector<control::ObjectSighting>& sightings() const { return sightings_; }

 private:
  struct CameraResource;
  void Localise(CameraResource& r, const sim::SensorSample& sample,
                const control::ExpectedObject& expected);

  const control::TaskModel& model_;
  const perception::ObjectAppearance& object_;
  const sim::RobotDrive& drive_;
  std::vector<std::unique_ptr<CameraResource>> cameras_;
  std::vector<control::ObjectSighting> sightings_;
  /// per suite camera: the newest delivered frame not yet processed
  std::vector<std::optional<sim::CameraFrame>> latest_;
};

}  // namespace kitchensim::cli
