#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/robot/robot_articulation.h"

namespace kitchensim::cli {

/// A collision of the robot: a contact pushing harder than the threshold that is not the hand
/// handling an object.
struct Collision {
  double time_s = 0.0;
  std::string link, node;
  double force_N = 0.0;
};

/// Watches the robot's contacts step by step for collisions with props, furniture and walls
/// (issue 7's success criterion). The hand (links beyond the wrist sensor) may touch the task's
/// object, and whatever a pad holds, with any force: that is grasping and placing. Everything
/// else counts once per contact episode, when its normal force first reaches the threshold; a
/// pair is in contact again after its force fell below half the threshold. Per-episode state.
class CollisionMonitor {
 public:
  /// @param threshold_N contact normal force that makes a collision [N], > 0.
  /// @param task_object scene node of the task's object.
  CollisionMonitor(double threshold_N, std::string task_object);

  /// One physics step's contacts and pad readings; returns the collisions that began in it.
  std::vector<Collision> Update(double time_s, const std::vector<sim::RobotContact>& contacts,
                                const std::vector<sim::PadReading>& pads);

  int count() const { return count_; }
  double max_force_N() const { return max_force_N_; }  ///< over every counted contact

 private:
  double threshold_N_;
  std::string task_object_;
  std::set<std::pair<std::string, std::string>> in_contact_;  // (link, node) above threshold/2
  int count_ = 0;
  double max_force_N_ = 0.0;
};

}  // namespace kitchensim::cli
