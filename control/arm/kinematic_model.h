#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/robot_description.h"

namespace kitchensim::control {

/// 6 x N geometric Jacobian: rows 0-2 angular velocity, rows 3-5 linear velocity.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;
/// A twist or pose error [w; v]: angular part first (rad/s or rad), then linear (m/s or m).
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// A link of the kinematic tree. Links are numbered parents-before-children (depth-first from
/// the root, children in the order their joints appear in the URDF); link 0 is the root.
struct KinematicLink {
  std::string name;
  int parent_joint = -1;  ///< index into joints(), -1 for the root
  int parent_link = -1;   ///< index into links(), -1 for the root
  std::vector<int> child_joints;
  double mass = 0.0;  ///< kg, 0 when the URDF gives no inertial
  bool has_inertial = false;
  bool has_geometry = false;  ///< any visual or collision geometry
};

/// A joint of the kinematic tree, numbered like its child link minus one (joint i has child link
/// i + 1), so joints are in depth-first order too.
struct KinematicJoint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();       ///< unit axis in the joint frame
  JointLimits limits;
  /// The q entry that drives the joint, -1 for fixed joints. The joint's position is
  /// multiplier * q[position_index] + offset: 1 and 0 except for URDF mimic joints, which follow
  /// another joint's entry and have none of their own.
  int position_index = -1;
  double multiplier = 1.0;
  double offset = 0.0;
  bool mimic = false;
};

/// The path between two links through the tree.
struct KinematicChain {
  int base_link = -1;
  int tip_link = -1;
  std::vector<int> links;             ///< base, ..., tip
  std::vector<int> joints;            ///< the joints crossed, in path order
  std::vector<int> position_indices;  ///< q indices of the moving joints among them, in order
};

/// The kinematics of a URDF robot: a tree of links and joints, forward kinematics of every link
/// frame and geometric Jacobians. Immutable after construction; thread-safe to share.
///
/// Frames: B is the root link's frame (the robot base; the scene gives X_WB). Every function
/// below returns poses and Jacobians in B. The configuration q holds one value per independent
/// moving (revolute, continuous, prismatic) joint, in depth-first joint order: rad for revolute
/// and continuous joints, m for prismatic ones. Mimic joints have no entry: they follow theirs.
class KinematicModel {
 public:
  /// Loads and checks a URDF file (see LoadRobotDescription).
  /// @throws InputError as LoadRobotDescription.
  static KinematicModel FromUrdfFile(const std::filesystem::path& urdf_file,
                                     const std::vector<std::filesystem::path>& search_path = {});

  explicit KinematicModel(const RobotDescription& description);

  const std::string& name() const { return name_; }
  const std::vector<KinematicLink>& links() const { return links_; }
  const std::vector<KinematicJoint>& joints() const { return joints_; }
  /// Number of entries of q (independent moving joints).
  int num_positions() const { return static_cast<int>(position_joints_.size()); }
  /// Moving joints' names in q order.
  const std::vector<std::string>& position_names() const { return position_names_; }
  /// Joint index (into joints()) of q entry i.
  int PositionJoint(int i) const { return position_joints_.at(i); }

  /// Per q entry: position limits (rad or m; +-inf for continuous joints), velocity limits
  /// (rad/s or m/s) and effort limits (N m or N) as the URDF gives them.
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  const Eigen::VectorXd& velocity_limits() const { return velocity_; }
  const Eigen::VectorXd& effort_limits() const { return effort_; }
  /// q with each entry clamped into its position limits.
  Eigen::VectorXd ClampToLimits(const Eigen::VectorXd& q) const;
  /// Whether every entry of q is within its limits widened by `tolerance`.
  bool IsWithinLimits(const Eigen::VectorXd& q, double tolerance = 0.0) const;
  /// The middle of each joint's range (0 for unbounded joints).
  Eigen::VectorXd MidRangePositions() const;

  /// Sum of all link masses, kg.
  double total_mass() const;
  /// The link with this name, or nullopt.
  std::optional<int> FindLink(std::string_view name) const;
  /// The link with this name.
  /// @throws std::invalid_argument when there is none (a programming error or an unchecked
  ///         user name: check user names with FindLink and report them as InputError).
  int LinkIndex(std::string_view name) const;
  /// Links without child joints, in link order.
  std::vector<int> LeafLinks() const;
  /// Whether the link is a named frame (a mount): attached by a fixed joint, with no geometry
  /// and no mass.
  bool IsFrame(int link) const;

  /// The path from `base_link` to `tip_link` (up from the base to the common ancestor, then down).
  KinematicChain Chain(int base_link, int tip_link) const;

  /// X_BL of every link, indexed like links().
  /// @pre q.size() == num_positions() (checked; std::invalid_argument otherwise).
  std::vector<Eigen::Isometry3d> ForwardKinematics(const Eigen::VectorXd& q) const;
  /// X_BF of one link frame F.
  Eigen::Isometry3d FramePose(const Eigen::VectorXd& q, int link) const;
  /// X_AF: frame F's pose in frame A.
  Eigen::Isometry3d RelativePose(const Eigen::VectorXd& q, int frame_a, int frame_f) const;

  /// Geometric Jacobian of frame F's origin in B, 6 x num_positions():
  /// [w_BF; v_BF] = J * qdot, with w_BF F's angular velocity and v_BF the velocity of F's origin,
  /// both measured and expressed in B. Columns of joints that do not move F are zero.
  Jacobian FrameJacobian(const Eigen::VectorXd& q, int link) const;
  /// Jacobian of F relative to A, measured and expressed in A, 6 x num_positions():
  /// [w_AF_A; v_AF_A] = J * qdot with v_AF_A the time derivative of p_AF in A. Joints between
  /// the root and A contribute through A's motion (this is the Jacobian of X_AF, not of X_BF).
  Jacobian RelativeJacobian(const Eigen::VectorXd& q, int frame_a, int frame_f) const;

  // The same from the poses ForwardKinematics(q) gave, for a caller that needs poses and
  // Jacobians of one configuration (one forward pass instead of one per quantity).
  Jacobian FrameJacobianFromPoses(const std::vector<Eigen::Isometry3d>& X_BL, int link) const;
  Jacobian RelativeJacobianFromPoses(const std::vector<Eigen::Isometry3d>& X_BL, int frame_a,
                                     int frame_f) const;

 private:
  void CheckSize(const Eigen::VectorXd& q) const;

  std::string name_;
  std::vector<KinematicLink> links_;
  std::vector<KinematicJoint> joints_;
  std::vector<int> position_joints_;
  std::vector<std::string> position_names_;
  Eigen::VectorXd lower_, upper_, velocity_, effort_;
};

/// The pose error that takes X_AE to X_AD, in A: [rotation vector of R_AD * R_AE^T; p_AD - p_AE]
/// (rad, m). Zero when the poses agree; for small errors it is the twist that closes the gap in
/// unit time.
Vector6d PoseError(const Eigen::Isometry3d& X_AE, const Eigen::Isometry3d& X_AD);

}  // namespace kitchensim::control
