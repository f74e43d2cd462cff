#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "control/arm/kinematic_model.h"
#include "control/task/task_definition.h"
#include "control/task/task_spec.h"

namespace kitchensim::control {

/// The robot's links a task uses, resolved in its kinematic model.
struct TaskRobot {
  int base_link = -1;
  int tcp_link = -1;
  int head_camera_link = -1;
  int posture_link = -1;
  int shoulder_link = -1;  ///< the child link of the arm chain's first moving joint
};

/// A task bound to a robot and an episode's a-priori knowledge (model, shared read-only by the
/// episode's state): the task definition (net, skills, vocabulary), the robot's kinematic model
/// and links, and the TaskSpec. Cheap to make: a sweep shares the definition and the kinematics
/// and makes one per episode spec.
class TaskModel {
 public:
  /// @throws InputError (the task file's `robot:` line) when a link it names is not in the robot.
  TaskModel(std::shared_ptr<const TaskDefinition> definition,
            std::shared_ptr<const KinematicModel> kinematics, TaskSpec spec);

  const TaskDefinition& definition() const { return *definition_; }
  const std::shared_ptr<const TaskDefinition>& shared_definition() const { return definition_; }
  const petri::PetriNet& net() const { return definition_->net(); }
  const SkillLibrary& library() const { return definition_->library(); }
  const TaskResources& resources() const { return definition_->resources(); }
  const KinematicModel& kinematics() const { return *kinematics_; }
  const std::shared_ptr<const KinematicModel>& shared_kinematics() const { return kinematics_; }
  const TaskSpec& spec() const { return spec_; }
  const TaskRobot& robot() const { return robot_; }
  const TaskRobotNames& robot_names() const { return definition_->robot(); }
  const SkillBinding& skill(int index) const { return definition_->skill(index); }

  /// The top-down grasp pose of an object standing at p_WO on the support: tcp z down, the
  /// fingers closing along world y, at the grasp height above the support [world].
  Eigen::Isometry3d GraspPose(const Eigen::Vector3d& p_WO) const;

 private:
  std::shared_ptr<const TaskDefinition> definition_;
  std::shared_ptr<const KinematicModel> kinematics_;
  TaskSpec spec_;
  TaskRobot robot_;
};

/// The top-down grasp orientation R_WE: the approach axis (tcp z) points down, the fingers close
/// along world y.
Eigen::Matrix3d TopDownGraspRotation();

}  // namespace kitchensim::control
