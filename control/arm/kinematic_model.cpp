#include "control/arm/kinematic_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace kitchensim::control {
namespace {

// The motion of a joint's child relative to the joint frame at position q.
Eigen::Isometry3d JointMotion(const KinematicJoint& joint, double q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      X.linear() = Eigen::AngleAxisd(q, joint.axis_J).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      X.translation() = q * joint.axis_J;
      break;
    case JointType::kFixed:
      break;
  }
  return X;
}

double JointPosition(const KinematicJoint& joint, const Eigen::VectorXd& q) {
  if (joint.position_index < 0) return 0.0;
  return joint.multiplier * q[joint.position_index] + joint.offset;
}

}  // namespace

KinematicModel KinematicModel::FromUrdfFile(const std::filesystem::path& urdf_file,
                                            const std::vector<std::filesystem::path>& search_path) {
  return KinematicModel(LoadRobotDescription(urdf_file, search_path));
}

KinematicModel::KinematicModel(const RobotDescription& description) : name_(description.name) {
  std::map<std::string, const LinkDescription*> link_by_name;
  for (const LinkDescription& link : description.links) link_by_name[link.name] = &link;
  std::map<std::string, std::vector<const JointDescription*>> children;  // document order
  for (const JointDescription& joint : description.joints) {
    children[joint.parent_link].push_back(&joint);
  }

  auto add_link = [&](const std::string& name, int parent_joint, int parent_link) {
    const LinkDescription& in = *link_by_name.at(name);
    KinematicLink link;
    link.name = name;
    link.parent_joint = parent_joint;
    link.parent_link = parent_link;
    link.has_inertial = in.inertial.has_value();
    link.mass = in.inertial ? in.inertial->mass : 0.0;
    link.has_geometry = !in.visuals.empty() || !in.collisions.empty();
    links_.push_back(std::move(link));
    return static_cast<int>(links_.size()) - 1;
  };

  // depth-first, children in document order: parents come before children
  add_link(description.root_link, -1, -1);
  std::vector<std::pair<int, const JointDescription*>> stack;  // (parent link index, joint)
  auto push_children = [&](int link_index) {
    const auto& list = children[links_[link_index].name];
    for (auto it = list.rbegin(); it != list.rend(); ++it) stack.emplace_back(link_index, *it);
  };
  push_children(0);
  while (!stack.empty()) {
    const auto [parent, in] = stack.back();
    stack.pop_back();
    KinematicJoint joint;
    joint.name = in->name;
    joint.type = in->type;
    joint.parent_link = parent;
    joint.X_PJ = in->X_PJ;
    joint.axis_J = in->axis_J;
    joint.limits = in->limits;
    const int joint_index = static_cast<int>(joints_.size());
    joint.child_link = add_link(in->child_link, joint_index, parent);
    links_[parent].child_joints.push_back(joint_index);
    if (joint.type != JointType::kFixed && in->mimic_joint.empty()) {
      joint.position_index = static_cast<int>(position_joints_.size());
      position_joints_.push_back(joint_index);
      position_names_.push_back(joint.name);
    }
    joints_.push_back(std::move(joint));
    push_children(joints_.back().child_link);
  }
  // mimic joints take their leader's q entry once every leader has one
  for (const JointDescription& in : description.joints) {
    if (in.mimic_joint.empty()) continue;
    auto index_of = [&](const std::string& name) {
      for (std::size_t j = 0; j < joints_.size(); ++j) {
        if (joints_[j].name == name) return static_cast<int>(j);
      }
      throw std::invalid_argument("KinematicModel: no joint '" + name + "'");
    };
    KinematicJoint& joint = joints_[index_of(in.name)];
    const KinematicJoint& leader = joints_[index_of(in.mimic_joint)];
    if (leader.position_index < 0) {
      throw std::invalid_argument("KinematicModel: joint '" + in.name +
                                  "' mimics a joint without a q entry");
    }
    joint.position_index = leader.position_index;
    joint.multiplier = in.mimic_multiplier;
    joint.offset = in.mimic_offset;
    joint.mimic = true;
  }

  const int n = num_positions();
  lower_.resize(n);
  upper_.resize(n);
  velocity_.resize(n);
  effort_.resize(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& limits = joints_[position_joints_[i]].limits;
    lower_[i] = limits.lower;
    upper_[i] = limits.upper;
    velocity_[i] = limits.velocity;
    effort_[i] = limits.effort;
  }
}

void KinematicModel::CheckSize(const Eigen::VectorXd& q) const {
  if (q.size() != num_positions()) {
    throw std::invalid_argument("KinematicModel '" + name_ + "': q has " +
                                std::to_string(q.size()) + " entries, the robot has " +
                                std::to_string(num_positions()) + " moving joints");
  }
}

Eigen::VectorXd KinematicModel::ClampToLimits(const Eigen::VectorXd& q) const {
  CheckSize(q);
  return q.cwiseMax(lower_).cwiseMin(upper_);
}

bool KinematicModel::IsWithinLimits(const Eigen::VectorXd& q, double tolerance) const {
  CheckSize(q);
  return ((q.array() >= lower_.array() - tolerance) && (q.array() <= upper_.array() + tolerance))
      .all();
}

Eigen::VectorXd KinematicModel::MidRangePositions() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(num_positions());
  for (int i = 0; i < num_positions(); ++i) {
    if (std::isfinite(lower_[i]) && std::isfinite(upper_[i])) q[i] = 0.5 * (lower_[i] + upper_[i]);
  }
  return q;
}

double KinematicModel::total_mass() const {
  double mass = 0.0;
  for (const KinematicLink& link : links_) mass += link.mass;
  return mass;
}

std::optional<int> KinematicModel::FindLink(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

int KinematicModel::LinkIndex(std::string_view name) const {
  if (auto index = FindLink(name)) return *index;
  throw std::invalid_argument("robot '" + name_ + "' has no link '" + std::string(name) + "'");
}

std::vector<int> KinematicModel::LeafLinks() const {
  std::vector<int> leaves;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].child_joints.empty()) leaves.push_back(static_cast<int>(i));
  }
  return leaves;
}

bool KinematicModel::IsFrame(int link) const {
  const KinematicLink& l = links_.at(link);
  return l.parent_joint >= 0 && joints_[l.parent_joint].type == JointType::kFixed &&
         !l.has_geometry && l.mass == 0.0;
}

KinematicChain KinematicModel::Chain(int base_link, int tip_link) const {
  auto ancestors = [&](int link) {
    std::vector<int> path;  // link, parent, ..., root
    for (int l = link; l >= 0; l = links_.at(l).parent_link) path.push_back(l);
    return path;
  };
  const std::vector<int> up = ancestors(base_link);
  const std::vector<int> down = ancestors(tip_link);
  // the common ancestor is the first link of `up` that is also on `down`
  std::size_t i_up = 0;
  std::size_t i_down = 0;
  for (; i_up < up.size(); ++i_up) {
    auto it = std::find(down.begin(), down.end(), up[i_up]);
    if (it != down.end()) {
      i_down = static_cast<std::size_t>(it - down.begin());
      break;
    }
  }
  KinematicChain chain;
  chain.base_link = base_link;
  chain.tip_link = tip_link;
  for (std::size_t k = 0; k < i_up; ++k) {
    chain.links.push_back(up[k]);
    chain.joints.push_back(links_[up[k]].parent_joint);
  }
  chain.links.push_back(up[i_up]);
  for (std::size_t k = i_down; k-- > 0;) {
    chain.links.push_back(down[k]);
    chain.joints.push_back(links_[down[k]].parent_joint);
  }
  for (int joint : chain.joints) {
    const int i = joints_[joint].position_index;
    // a mimic joint shares its leader's entry: list each entry once
    if (i >= 0 && std::find(chain.position_indices.begin(), chain.position_indices.end(), i) ==
                      chain.position_indices.end()) {
      chain.position_indices.push_back(i);
    }
  }
  return chain;
}

std::vector<Eigen::Isometry3d> KinematicModel::ForwardKinematics(const Eigen::VectorXd& q) const {
  CheckSize(q);
  std::vector<Eigen::Isometry3d> X_BL(links_.size(), Eigen::Isometry3d::Identity());
  // joint i's child is link i + 1 and its parent comes earlier, so one pass suffices
  for (const KinematicJoint& joint : joints_) {
    const double position = JointPosition(joint, q);
    X_BL[joint.child_link] = X_BL[joint.parent_link] * joint.X_PJ * JointMotion(joint, position);
  }
  return X_BL;
}

Eigen::Isometry3d KinematicModel::FramePose(const Eigen::VectorXd& q, int link) const {
  CheckSize(q);
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  for (int l = link; links_.at(l).parent_joint >= 0; l = links_[l].parent_link) {
    const KinematicJoint& joint = joints_[links_[l].parent_joint];
    const double position = JointPosition(joint, q);
    X_BF = joint.X_PJ * JointMotion(joint, position) * X_BF;
  }
  return X_BF;
}

Eigen::Isometry3d KinematicModel::RelativePose(const Eigen::VectorXd& q, int frame_a,
                                               int frame_f) const {
  return FramePose(q, frame_a).inverse() * FramePose(q, frame_f);
}

Jacobian KinematicModel::FrameJacobianFromPoses(const std::vector<Eigen::Isometry3d>& X_BL,
                                                int link) const {
  Jacobian J = Jacobian::Zero(6, num_positions());
  const Eigen::Vector3d p_BF = X_BL.at(link).translation();
  for (int l = link; links_[l].parent_joint >= 0; l = links_[l].parent_link) {
    const KinematicJoint& joint = joints_[links_[l].parent_joint];
    if (joint.position_index < 0) continue;
    // the axis is fixed in both the joint frame and the child frame: use the child's pose
    const Eigen::Vector3d a_B = X_BL[joint.child_link].linear() * joint.axis_J;
    const Eigen::Vector3d p_BJ = X_BL[joint.child_link].translation();
    // += and the multiplier: a mimic joint adds to its leader's column
    const double m = joint.multiplier;
    if (joint.type == JointType::kPrismatic) {
      J.block<3, 1>(3, joint.position_index) += m * a_B;
    } else {
      J.block<3, 1>(0, joint.position_index) += m * a_B;
      J.block<3, 1>(3, joint.position_index) += m * a_B.cross(p_BF - p_BJ);
    }
  }
  return J;
}

Jacobian KinematicModel::FrameJacobian(const Eigen::VectorXd& q, int link) const {
  return FrameJacobianFromPoses(ForwardKinematics(q), link);
}

Jacobian KinematicModel::RelativeJacobian(const Eigen::VectorXd& q, int frame_a,
                                          int frame_f) const {
  return RelativeJacobianFromPoses(ForwardKinematics(q), frame_a, frame_f);
}

Jacobian KinematicModel::RelativeJacobianFromPoses(const std::vector<Eigen::Isometry3d>& X_BL,
                                                   int frame_a, int frame_f) const {
  const Jacobian J_F = FrameJacobianFromPoses(X_BL, frame_f);
  if (frame_a == 0) return J_F;
  const Jacobian J_A = FrameJacobianFromPoses(X_BL, frame_a);
  const Eigen::Matrix3d R_AB = X_BL[frame_a].linear().transpose();
  const Eigen::Vector3d d_B = X_BL[frame_f].translation() - X_BL[frame_a].translation();
  Jacobian J(6, num_positions());
  for (int i = 0; i < num_positions(); ++i) {
    const Eigen::Vector3d w_A = J_A.block<3, 1>(0, i);
    J.block<3, 1>(0, i) = R_AB * (J_F.block<3, 1>(0, i) - w_A);
    // d/dt p_AF seen from A: the relative velocity minus A's rotation carrying F's offset
    J.block<3, 1>(3, i) = R_AB * (J_F.block<3, 1>(3, i) - J_A.block<3, 1>(3, i) + d_B.cross(w_A));
  }
  return J;
}

Vector6d PoseError(const Eigen::Isometry3d& X_AE, const Eigen::Isometry3d& X_AD) {
  Vector6d error;
  const Eigen::AngleAxisd rotation(X_AD.linear() * X_AE.linear().transpose());
  error.head<3>() = rotation.angle() * rotation.axis();
  error.tail<3>() = X_AD.translation() - X_AE.translation();
  return error;
}

}  // namespace kitchensim::control
