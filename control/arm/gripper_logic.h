#pragma once

#include <optional>
#include <string>

namespace kitchensim::control {

/// Thresholds of the parallel-jaw gripper logic. Widths are the distance between the pads, m.
struct GripperOptions {
  double open_width = 0.08;        ///< fully open (the default robot: 2 x 0.04 m)
  double closed_width = 0.0;       ///< fully closed, pads touching
  double speed = 0.05;             ///< commanded opening or closing speed, m/s
  double grip_force = 40.0;        ///< force limit while closing and holding, N
  double position_margin = 0.002;  ///< "reached" tolerance on widths, m
  /// Stall: the width moves slower than `stall_speed` for `stall_time` (the fingers have met
  /// something). A stall short of closed is contact; at closed it is an empty grasp.
  double stall_speed = 0.003;  ///< m/s
  double stall_time = 0.08;    ///< s
  /// A measured finger force at or above this is contact at once, without waiting for a stall.
  double contact_force = 8.0;  ///< N
  /// While holding, the width shrinking this much below the contact width means the object
  /// slipped out or was crushed.
  double lost_width_drop = 0.006;  ///< m
};

enum class GripperState {
  kIdle,  ///< no command yet
  kOpening,
  kOpen,         ///< reached the open width
  kOpenBlocked,  ///< stalled while opening (an obstacle outside the fingers)
  kClosing,
  kHolding,      ///< closed on an object: contact by stall or force short of fully closed
  kClosedEmpty,  ///< closed all the way without meeting anything
  kLost,         ///< was holding; the object is gone
};

const char* GripperStateName(GripperState state);

/// What the gripper measured this tick.
struct GripperReading {
  double time = 0.0;            ///< s, increasing
  double width = 0.0;           ///< pad distance, m
  std::optional<double> force;  ///< squeezing force on the pads, N, when a sensor reports it
};

/// What the gripper's opening controller should do.
struct GripperCommand {
  double target_width = 0.0;  ///< m
  double max_speed = 0.0;     ///< m/s
  double max_force = 0.0;     ///< N
};

/// Open and close logic of a parallel-jaw gripper with contact detection from stall or force.
/// Pure logic on given readings: no physics, so it runs on a real gripper as on a simulated one.
/// Per-episode state; one instance per gripper.
class GripperLogic {
 public:
  explicit GripperLogic(GripperOptions options = {});

  /// Start opening (from any state).
  void Open();
  /// Start closing (from any state).
  void Close();
  /// The force limit of every command from now on [N] (a skill's grip force).
  void set_grip_force(double force_N) { options_.grip_force = force_N; }
  /// Advances the state with this tick's reading and returns the command for the next tick.
  GripperCommand Update(const GripperReading& reading);

  GripperState state() const { return state_; }
  const GripperOptions& options() const { return options_; }
  /// Whether an object is between the pads (holding).
  bool holding() const { return state_ == GripperState::kHolding; }
  /// The width at which contact was detected, m (meaningful while holding or lost).
  double contact_width() const { return contact_width_; }

 private:
  void StartMotion(GripperState state);
  GripperCommand Command() const;

  GripperOptions options_;
  GripperState state_ = GripperState::kIdle;
  std::optional<GripperReading> last_;
  double still_since_ = 0.0;  // time since the width stopped moving, s
  double contact_width_ = 0.0;
  bool motion_started_ = false;  // a stall counts only after the first reading of a motion
};

}  // namespace kitchensim::control
