#include "sim/robot/robot_drive.h"

#include <algorithm>

namespace kitchensim::sim {

RobotDrive::RobotDrive(RobotArticulation& robot, const std::vector<std::string>& joint_names,
                       double gripper_open_width_m, std::string gripper_fault)
    : robot_(robot),
      open_width_m_(gripper_open_width_m),
      gripper_fault_(std::move(gripper_fault)),
      width_command_m_(gripper_open_width_m) {
  for (const std::string& name : joint_names) {
    const auto j = robot.JointIndex(name);
    to_robot_.push_back(j ? *j : -1);
    finger_.push_back(j && robot.IsFingerJoint(*j));
  }
}

Eigen::VectorXd RobotDrive::ToController(const Eigen::VectorXd& q_articulation) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(to_robot_.size()));
  for (std::size_t i = 0; i < to_robot_.size(); ++i) {
    if (to_robot_[i] >= 0) q[static_cast<Eigen::Index>(i)] = q_articulation[to_robot_[i]];
  }
  return q;
}

void RobotDrive::Begin(const Eigen::VectorXd& q, double gripper_force_N) {
  Eigen::VectorXd q_robot = robot_.positions();
  for (std::size_t i = 0; i < to_robot_.size(); ++i) {
    if (to_robot_[i] >= 0 && !finger_[i]) q_robot[to_robot_[i]] = q[static_cast<Eigen::Index>(i)];
  }
  robot_.ResetPositions(q_robot);
  robot_.CommandGripper(open_width_m_, gripper_force_N);
  width_command_m_ = open_width_m_;
}

void RobotDrive::Apply(const DriveCommand& command, const SensorFaults& faults, double t_s,
                       double dt) {
  for (std::size_t i = 0; i < to_robot_.size(); ++i) {
    if (to_robot_[i] < 0 || finger_[i]) continue;
    const auto k = static_cast<Eigen::Index>(i);
    robot_.CommandJoint(to_robot_[i], command.q[k], command.v[k], command.effort[k]);
  }
  const double step = command.gripper_speed_mps * dt;
  // a reversal starts from where the fingers are, not from the last command (which a held
  // object kept them from reaching)
  const double width = robot_.gripper_width();
  if ((command.gripper_width_m > width_command_m_ && width_command_m_ < width) ||
      (command.gripper_width_m < width_command_m_ && width_command_m_ > width)) {
    width_command_m_ = width;
  }
  width_command_m_ += std::clamp(command.gripper_width_m - width_command_m_, -step, step);
  // the command ramp starts again from where the fingers are when a fault ends
  if (!gripper_fault_.empty() && faults.IsDown(gripper_fault_, t_s)) {
    width_command_m_ = open_width_m_;
    robot_.CommandGripper(open_width_m_, command.gripper_force_N);
  } else {
    robot_.CommandGripper(width_command_m_, command.gripper_force_N);
  }
}

}  // namespace kitchensim::sim
