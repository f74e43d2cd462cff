#pragma once

#include <set>
#include <string>
#include <vector>

#include "cli/event_log.h"
#include "cli/trace_recorder.h"
#include "control/task/task_executive.h"
#include "sim/physics/physics_world.h"
#include "sim/sensors/sensor_suite.h"

namespace kitchensim::cli {

/// What an episode's summary reports of its task.
struct TaskCounts {
  int switches = 0;     ///< optional switches fired (between alternative skills)
  int corrections = 0;  ///< corrective moves entered (skills with a corrective controller)
  int transitions = 0;
  int objects_placed = 0;
  double placed_error_m = -1.0;  ///< the largest horizontal distance of an object from its place
                                 ///< (B, or a queued object's) at the end
};

/// The task's part of trace.csv and events.csv, and its counts. Columns: `active_skill` (the
/// first process's skill) and `<process>_skill` for the others; every skill's `_E`, `_a`,
/// `_Ea` and memory factor `_m`; every sensing resource's `_av`, `_q`, `_E` and fuzzy inputs
/// (`_illumination`,
/// `_noise`, `_range`); each camera resource's `_occluded` flag and estimate
/// (`_est_x_m`, ...); the task object's true position (`target_true_x_m`, ...); the gripper's
/// state and the wrist force along world z. Events: transitions fired, the decisions that fired
/// them, the waits of the decision unit (when every alternative is at E*a = 0, once as each
/// begins), notes. Per-episode state.
class TaskRecorder {
 public:
  /// @param object_node the task object's scene node (ground truth).
  TaskRecorder(const control::TaskModel& model, int object_node);

  /// Declares the columns. Call once before the first row.
  void DeclareColumns(TraceRecorder& trace);
  /// This tick's cells and events.
  void Record(double t_s, const control::TaskExecutive& executive,
              const control::TaskObservation& observation, const sim::PhysicsWorld& world,
              TraceRecorder& trace, EventLog& events);

  const TaskCounts& counts() const { return counts_; }

 private:
  void RecordEvents(double t_s, const control::TaskExecutive& executive,
                    const sim::PhysicsWorld& world, EventLog& events);
  void RecordResources(const control::TaskExecutive& executive,
                       const control::TaskObservation& observation, TraceRecorder& trace) const;
  /// The largest horizontal distance of a placed object from its place [m].
  double PlaceError(const control::TaskExecutive& executive, const sim::PhysicsWorld& world) const;

  const control::TaskModel& model_;
  int object_node_;
  TaskCounts counts_;
  std::set<std::string> waiting_;        // places whose decision waits (every E*a at 0)
  std::vector<int> recorded_resources_;  // resources with trace columns
  std::vector<int> camera_resources_;
  int c_first_process_ = -1, c_first_skill_ = -1, c_first_resource_ = -1, c_occluded_ = -1,
      c_estimates_ = -1, c_target_ = -1, c_truth_ = -1, c_gripper_state_ = -1, c_force_ = -1,
      c_held_ = -1;
};

}  // namespace kitchensim::cli
