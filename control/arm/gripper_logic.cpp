#include "control/arm/gripper_logic.h"

#include <cmath>

namespace kitchensim::control {

const char* GripperStateName(GripperState state) {
  switch (state) {
    case GripperState::kIdle:
      return "idle";
    case GripperState::kOpening:
      return "opening";
    case GripperState::kOpen:
      return "open";
    case GripperState::kOpenBlocked:
      return "open_blocked";
    case GripperState::kClosing:
      return "closing";
    case GripperState::kHolding:
      return "holding";
    case GripperState::kClosedEmpty:
      return "closed_empty";
    case GripperState::kLost:
      return "lost";
  }
  return "?";
}

GripperLogic::GripperLogic(GripperOptions options) : options_(options) {}

void GripperLogic::StartMotion(GripperState state) {
  state_ = state;
  still_since_ = 0.0;
  motion_started_ = false;
}

void GripperLogic::Open() { StartMotion(GripperState::kOpening); }
void GripperLogic::Close() { StartMotion(GripperState::kClosing); }

GripperCommand GripperLogic::Update(const GripperReading& reading) {
  const bool moving_state = state_ == GripperState::kOpening || state_ == GripperState::kClosing;
  // the stall clock: time the width has stayed (nearly) still during a motion
  if (moving_state && last_ && motion_started_) {
    const double dt = reading.time - last_->time;
    const double speed = dt > 0.0 ? std::abs(reading.width - last_->width) / dt : 0.0;
    still_since_ = speed < options_.stall_speed ? still_since_ + dt : 0.0;
  } else {
    still_since_ = 0.0;
  }
  if (moving_state) motion_started_ = true;
  const bool stalled = still_since_ >= options_.stall_time;
  const double margin = options_.position_margin;

  switch (state_) {
    case GripperState::kClosing:
      if (reading.width <= options_.closed_width + margin) {
        state_ = GripperState::kClosedEmpty;
      } else if ((reading.force && *reading.force >= options_.contact_force) || stalled) {
        state_ = GripperState::kHolding;
        contact_width_ = reading.width;
      }
      break;
    case GripperState::kOpening:
      if (reading.width >= options_.open_width - margin) {
        state_ = GripperState::kOpen;
      } else if (stalled) {
        state_ = GripperState::kOpenBlocked;
      }
      break;
    case GripperState::kHolding:
      if (reading.width <= options_.closed_width + margin ||
          reading.width < contact_width_ - options_.lost_width_drop) {
        state_ = GripperState::kLost;
      }
      break;
    default:
      break;
  }
  last_ = reading;
  return Command();
}

GripperCommand GripperLogic::Command() const {
  GripperCommand command;
  command.max_speed = options_.speed;
  command.max_force = options_.grip_force;
  switch (state_) {
    case GripperState::kOpening:
    case GripperState::kOpen:
      command.target_width = options_.open_width;
      break;
    case GripperState::kIdle:
    case GripperState::kOpenBlocked:
      // stop pushing against whatever blocks the fingers
      command.target_width = last_ ? last_->width : options_.open_width;
      break;
    case GripperState::kClosing:
    case GripperState::kHolding:
    case GripperState::kClosedEmpty:
    case GripperState::kLost:
      // keep squeezing toward closed: the force limit, not the position, sets the grip
      command.target_width = options_.closed_width;
      break;
  }
  return command;
}

}  // namespace kitchensim::control
