#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/disturbances/sensor_faults.h"
#include "sim/robot/robot_articulation.h"

namespace kitchensim::sim {

/// What a controller commands for one tick, in its own joint order (act stage input).
struct DriveCommand {
  Eigen::VectorXd q;       ///< joint position targets [rad or m]
  Eigen::VectorXd v;       ///< feed-forward joint velocities [rad/s or m/s]
  Eigen::VectorXd effort;  ///< per joint: the motor's force limit [N m or N]
  double gripper_width_m = 0.08;
  double gripper_force_N = 40.0;
  double gripper_speed_mps = 0.05;  ///< how fast the opening may change [m/s]
};

/// The act stage: a controller's joint commands to the articulation's motors, in the
/// controller's joint order (names), and the gripper's drive: the opening is ramped at the
/// commanded speed (fingers driven at the motors' full speed hit an object hard enough to ring
/// it), and a drive that faults (the gripper's sensor name switched off) springs open, as a
/// normally-open gripper does without power, dropping what it holds. Per-episode state; the
/// articulation must outlive it.
class RobotDrive {
 public:
  /// @param joint_names the controller's joint order; joints the articulation lacks are left
  ///        alone, finger joints are driven through the gripper.
  /// @param gripper_fault the sensor name whose fault springs the gripper open ("" for none).
  RobotDrive(RobotArticulation& robot, const std::vector<std::string>& joint_names,
             double gripper_open_width_m, std::string gripper_fault);

  /// Places the robot at rest at `q` (controller order; fingers left as they are) with the
  /// gripper open.
  void Begin(const Eigen::VectorXd& q, double gripper_force_N);
  /// One control tick of period dt [s].
  void Apply(const DriveCommand& command, const SensorFaults& faults, double t_s, double dt);
  /// `q` in the articulation's order -> the controller's order (joints it lacks: 0).
  Eigen::VectorXd ToController(const Eigen::VectorXd& q_articulation) const;

 private:
  RobotArticulation& robot_;
  std::vector<int> to_robot_;  // controller joint -> articulation joint, -1 when absent
  std::vector<bool> finger_;
  double open_width_m_;
  std::string gripper_fault_;
  double width_command_m_;  // the ramped opening command
};

}  // namespace kitchensim::sim
