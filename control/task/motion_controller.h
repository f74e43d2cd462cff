#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>

#include "control/task/tick_context.h"

namespace kitchensim::control {

/// What a hybrid motion asks of the arm and the head for one tick. The executive turns it into
/// joint velocities: a carrot on the line from the tcp to X_WD keeps the tcp at speed_fraction
/// times the robot's tcp speed (TaskRobotNames::max_tcp_speed_mps; the resolved-rate
/// controller's position gain times the carrot's distance), and the head's look-at controller
/// points the camera at look_at.
struct MotionCommand {
  Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();  ///< the tcp set-point [world]
  double speed_fraction = 1.0;                             ///< of the robot's tcp speed, in (0, 1]
  std::optional<Eigen::Vector3d> look_at;                  ///< [m, world]; none: keep looking
  double position_gain = 4.0;                              ///< resolved-rate gains [1/s]
  double orientation_gain = 4.0;
  /// The head's look-at rate gain [1/s]; 0: the robot's (TaskRobotNames::head_gain).
  double head_gain = 0.0;
};

/// One run of a hybrid motion: the per-execution state of a skill's HM (where a correction goes,
/// a touch search's grid, whether a put-down has let go), from the skill's place being entered
/// until it is left.
class MotionRun {
 public:
  virtual ~MotionRun() = default;
  /// Every tick while the place is marked, before the tick's conditions are evaluated: what the
  /// run observes (a search's audio-visual evidence). Default: nothing.
  virtual void Observe(TickContext& /*tick*/, const PlaceContext& /*place*/) {}
  /// One tick while this run moves the robot (its process is the highest-priority one that is
  /// not suspended and whose skill moves).
  virtual MotionCommand Step(TickContext& tick, const PlaceContext& place) = 0;
};

/// A hybrid motion primitive (HM of eq. 1): the model, built once from a skill file's
/// `hybrid_motion` with typed parameters (see Vocabulary), shared read-only by every episode.
class MotionController {
 public:
  virtual ~MotionController() = default;
  /// Starts a run as the skill's place is entered.
  virtual std::unique_ptr<MotionRun> Start(TickContext& tick, const PlaceContext& place) const = 0;
  /// False for a controller that moves nothing (hold): a process running it leaves the robot to
  /// a lower-priority process.
  virtual bool moves() const { return true; }
  /// The hand touches things on purpose while this runs (a grasp, a touch search, rising off a
  /// put-down): a sound from the hand's direction then is the robot's own (efference copy).
  virtual bool hand_in_contact() const { return false; }
  /// A corrective move (Fig. 13): counted as a correction in the episode's summary.
  virtual bool corrective() const { return false; }
  /// Its runs' Observe() reads the skill's measurements every tick the place is marked, its
  /// process suspended or not (a search's evidence): the sense stage measures for it then too.
  virtual bool observes() const { return false; }
  /// Where perception should associate detections while this runs, when the controller knows
  /// better than the task's default (a head searching after a sound: anything where it looks).
  virtual std::optional<ExpectedObject> Expectation(const TaskBelief& /*belief*/,
                                                    const TaskModel& /*model*/) const {
    return std::nullopt;
  }
};

}  // namespace kitchensim::control
