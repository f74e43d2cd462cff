#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/robot_description.h"
#include "sim/physics/physics_world.h"

namespace kitchensim::sim {

/// How a robot's multibody is built and driven.
struct ArticulationConfig {
  std::string prefix;  ///< node name prefix of the robot's links (see AddRobotNodes)
  /// Position-servo gain of Bullet's joint motors (per step; 1 = reach the target in one step
  /// if the effort limit allows). Chosen with the velocity gain for a critically damped, stable
  /// servo at 240 Hz on the default robot's link inertias.
  double position_gain = 0.3;
  double velocity_gain = 1.0;
  /// Effort used for joints whose URDF gives none (0 or missing) [N m or N].
  double default_effort = 50.0;
  /// Links that are tactile pads, and the prismatic finger joints of the gripper (their
  /// positions add up to the opening width); none by default (see ConfigFromSensors).
  std::vector<std::string> pad_links;
  std::vector<std::string> finger_joints;
  /// The link whose fixed joint to its parent is the wrist force-torque sensor, and the frame
  /// the wrench is expressed in; empty: no such sensor.
  std::string ft_link;
  std::string ft_frame;
};

/// A wrench measured by a force-torque sensor, in the sensor frame S, acting on the tool.
struct Wrench {
  Eigen::Vector3d force_S = Eigen::Vector3d::Zero();   ///< [N]
  Eigen::Vector3d torque_S = Eigen::Vector3d::Zero();  ///< about the sensor origin [N m]
};

/// One point where a finger pad touches something, over the last step.
struct PadContact {
  Eigen::Vector3d p_P = Eigen::Vector3d::Zero();  ///< the point in the pad link's frame P [m]
  double normal_force_N = 0.0;
};

/// What one finger pad feels.
struct PadReading {
  double normal_force_N = 0.0;  ///< summed contact normal force on the pad
  double slip_mps = 0.0;        ///< tangential speed of the touched object relative to the pad
  std::string touching;         ///< node the pad touches most, empty when none
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  ///< the pad link's pose
  std::vector<PadContact> contacts;  ///< where it is touched (what a tactile array samples)
};

/// A contact of one of the robot's links with something that is not the robot, over the last
/// step.
struct RobotContact {
  std::string link;             ///< URDF link
  std::string node;             ///< scene node touched
  bool tool = false;            ///< the link is beyond the wrist force-torque sensor (the hand)
  double normal_force_N = 0.0;  ///< summed contact normal force
};

/// One robot's Featherstone multibody in a PhysicsWorld (per-episode state): links from the
/// URDF, fixed base at the robot's placement, joint motors with the URDF's effort limits,
/// joint state, the wrist force-torque sensor and the finger pads.
///
/// Links with neither mass nor a moving joint (mount frames such as `palm` or `head_left`)
/// are not multibody links: their nodes follow their parent link rigidly.
class RobotArticulation {
 public:
  /// @param world must outlive the articulation. `robot_index` selects the scene's placement.
  RobotArticulation(PhysicsWorld& world, int robot_index, const RobotDescription& description,
                    ArticulationConfig config = {});
  ~RobotArticulation();
  RobotArticulation(const RobotArticulation&) = delete;
  RobotArticulation& operator=(const RobotArticulation&) = delete;

  /// Names of the moving joints, in URDF document order: the order of q, v and commands.
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  int num_joints() const { return static_cast<int>(joint_names_.size()); }
  std::optional<int> JointIndex(const std::string& name) const;

  Eigen::VectorXd positions() const;   ///< [rad or m]
  Eigen::VectorXd velocities() const;  ///< [rad/s or m/s]
  /// Places the robot in a configuration at rest (no dynamics), e.g. at the start. A mimic
  /// joint (URDF `<mimic>`) takes multiplier * q[leader] + offset, whatever q holds for it.
  void ResetPositions(const Eigen::VectorXd& q);

  /// Joint motor targets: positions with feed-forward velocities. The motors apply at most each
  /// joint's effort limit (scaled by `effort_scale`, for example to grip gently).
  void CommandPositions(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  /// Velocity control of every joint (position gain 0).
  void CommandVelocities(const Eigen::VectorXd& v);
  /// One joint: position target, feed-forward velocity and force limit [N or N m].
  /// Mimic joints have no drive of their own (a coupling makes them follow their leader);
  /// CommandPositions and CommandVelocities skip them.
  /// @throws std::invalid_argument for a mimic joint.
  void CommandJoint(int joint, double q, double v, double max_effort);

  /// Gripper: both fingers to half of `width_m` each, each pad squeezing with at most
  /// `max_force_N`. Fingers coupled by `<mimic>` are moved by their leader's drive, which then
  /// pushes with the force of every finger it moves.
  void CommandGripper(double width_m, double max_force_N);
  double gripper_width() const;

  /// The wrench that the tool (every link beyond the sensor) exerts on the sensor, in the sensor
  /// frame: contact forces on the distal links over the last step plus their weight. Inertial
  /// forces of the hand are neglected (the arm moves slowly when it matters). Noise-free; the
  /// sensor model adds noise.
  Wrench ForceTorque() const;
  /// Contact normal force and slip of each pad (config order).
  std::vector<PadReading> Pads() const;
  /// Every (link, touched node) pair in contact over the last step, ordered by link, then node.
  std::vector<RobotContact> Contacts() const;

  /// Nodes of the robot's links, by link name.
  std::optional<int> LinkNode(const std::string& link) const;
  /// Whether moving joint `joint` is one of the gripper's fingers (driven by CommandGripper).
  bool IsFingerJoint(int joint) const;
  /// The force-torque sensor frame S in the world, when the robot has one.
  std::optional<Eigen::Isometry3d> ForceTorqueFramePose() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<std::string> joint_names_;
};

/// Every robot the world's scene places, as an episode starts: each in its zero configuration,
/// held there by its joint motors, its nodes under the placement's prefix. In scene order.
std::vector<std::unique_ptr<RobotArticulation>> PlaceSceneRobots(PhysicsWorld& world);

/// The articulation of a robot placement: its prefix, and its pads, fingers and force-torque
/// sensor from its sensors file.
ArticulationConfig ConfigFromSensors(const RobotPlacement& robot);

}  // namespace kitchensim::sim
