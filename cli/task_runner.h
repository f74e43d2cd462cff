#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cli/episode_profile.h"
#include "cli/event_log.h"
#include "cli/frame_sink.h"
#include "cli/task_config.h"
#include "cli/trace_recorder.h"
#include "control/task/task_executive.h"
#include "perception/vision/palm_camera_localizer.h"
#include "perception/vision/quality_monitor.h"
#include "perception/vision/stereo_localizer.h"
#include "sim/disturbances/disturbance_schedule.h"
#include "sim/physics/physics_world.h"
#include "sim/render/camera_sensor.h"
#include "sim/render/renderer.h"
#include "sim/robot/robot_articulation.h"

namespace kitchensim::cli {

/// Counts the summary reports for a task episode.
struct TaskCounts {
  int switches = 0;     ///< approach switches between head stereo and palm camera
  int corrections = 0;  ///< corrective vertical and lateral moves
  int transitions = 0;
  int objects_placed = 0;
  double placed_error_m = -1.0;  ///< the largest horizontal distance of an object from its place
                                 ///< (B, or a T2 object's) at the end
};

/// The case study on the simulated robot, one control tick at a time (DESIGN.md "One control
/// tick"): the due cameras render, perception localises the task object in the stereo pair and
/// the palm camera (their calibration as OpenCV would read it), the executive decides and
/// moves, and the commands go to the joint motors. Per-episode state.
class TaskRunner {
 public:
  /// @param robot the scene's first robot, already in the world; both must outlive the runner.
  TaskRunner(const TaskConfig& config, const std::vector<sim::CameraSpec>& cameras,
             sim::PhysicsWorld& world, sim::RobotArticulation& robot, std::uint64_t seed,
             control::TaskPolicy policy);
  ~TaskRunner();

  /// Places the robot at its start configuration and the object at its start pose (t = 0).
  void Begin();
  /// Declares this runner's trace columns. Call once before the first row.
  void DeclareColumns(TraceRecorder& trace);
  /// One control tick at t_s: sense, decide, command the motors; fills this tick's trace cells
  /// and adds transitions, decisions and notes to the events.
  void Tick(double t_s, double dt, const sim::DisturbanceSchedule& disturbances,
            const std::vector<control::HeardSound>& sounds, TraceRecorder& trace, EventLog& events);

  bool done() const { return executive_.done(); }
  /// Stage timing for the episode benchmark (null: none).
  void set_profile(EpisodeProfile* profile) { profile_ = profile; }
  /// Receives every frame a camera delivers, before perception reads it (null: none).
  void set_frame_sink(FrameSink* sink) { frame_sink_ = sink; }
  const TaskCounts& counts() const { return counts_; }
  const control::TaskExecutive& executive() const { return executive_; }

 private:
  struct Camera;
  void Sense(double t_s, const sim::DisturbanceSchedule& disturbances);
  /// The largest horizontal distance of a placed object from its place [m].
  double PlaceError() const;

  const TaskConfig& config_;
  sim::PhysicsWorld& world_;
  sim::RobotArticulation& robot_;
  std::uint64_t seed_;
  control::TaskExecutive executive_;
  std::shared_ptr<const sim::RenderGeometry> geometry_;
  sim::Renderer renderer_;
  std::vector<std::unique_ptr<Camera>> cameras_;
  std::unique_ptr<perception::StereoLocalizer> stereo_;
  std::unique_ptr<perception::PalmCameraLocalizer> palm_;
  perception::VisualQualityMonitor stereo_quality_, palm_quality_;
  control::ObjectSighting head_sighting_, palm_sighting_;
  std::vector<int> to_sim_;  // model q index -> articulation joint index
  std::vector<bool> is_finger_;
  int object_node_ = -1;
  RandomStream ft_noise_;
  TaskCounts counts_;
  std::string previous_skill_;
  double gripper_width_cmd_ = 0.08;  // the ramped opening command [m]
  // trace columns
  int c_active_ = -1, c_listener_ = -1, c_first_skill_ = -1, c_first_resource_ = -1;
  int c_stereo_est_ = -1, c_palm_est_ = -1, c_truth_ = -1, c_occluded_ = -1, c_gripper_state_ = -1,
      c_force_ = -1;
  std::vector<std::string> resource_ids_;
  EpisodeProfile* profile_ = nullptr;
  FrameSink* frame_sink_ = nullptr;
};

}  // namespace kitchensim::cli
