#pragma once

#include <Eigen/Geometry>

#include "control/arm/gripper_logic.h"
#include "control/skills/skill_state.h"
#include "control/task/task_belief.h"
#include "control/task/task_observation.h"

namespace kitchensim::control {

class TaskModel;

/// A marked place of the task net as its skill's vocabulary sees it: when it was entered and
/// where the tcp was then.
struct PlaceContext {
  int place = -1;
  int skill = -1;  ///< index in the skill library, -1 for a place without a skill
  double entered_s = 0.0;
  Eigen::Vector3d p_WE_entry = Eigen::Vector3d::Zero();  ///< the tcp at entry [m, world]
};

/// One control tick as the task vocabulary (controllers, conditions, effects) sees it: the model,
/// this tick's observation, the task's per-episode knowledge and the gripper logic, and the
/// tick's kinematics computed once. Built by the executive; valid for one tick.
struct TickContext {
  const TaskModel& model;
  const TaskObservation& observation;
  TaskBelief& belief;
  GripperLogic& gripper;
  const std::vector<SkillUtility>& utilities;              ///< this tick's E, a, E*a per skill
  double dt = 0.01;                                        ///< the control period [s]
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();  ///< the tcp [world]
  Eigen::Vector3d p_WH = Eigen::Vector3d::Zero();          ///< the head camera's origin [m, world]

  double time_s() const { return observation.time_s; }
  Eigen::Vector3d p_WE() const { return X_WE.translation(); }
  double held_s(const PlaceContext& place) const { return observation.time_s - place.entered_s; }
};

}  // namespace kitchensim::control
