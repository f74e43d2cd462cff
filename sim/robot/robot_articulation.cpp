#include "sim/robot/robot_articulation.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "sim/physics/bullet_conversions.h"
#include "sim/physics/bullet_world.h"
#include "sim/physics/collision_shapes.h"
#include "sim/robot/robot_nodes.h"

namespace kitchensim::sim {
namespace {

// Links without mass still need some in Featherstone: a gram-sized stand-in, far below any
// real link, keeps the articulated-body inertia invertible.
constexpr double kMasslessLinkMass = 1e-3;
constexpr double kMasslessLinkInertia = 1e-7;
// A mimic joint's coupling to its leader carries up to this many times the follower's effort
// limit: a linkage is far stiffer than a drive, yet a bound keeps a jammed finger from
// launching the solver.
constexpr double kMimicCouplingEffortFactor = 20.0;

// The Bullet frame of a link: centre of mass with principal axes, in the URDF link frame L.
struct LinkFrame {
  Eigen::Isometry3d X_LK = Eigen::Isometry3d::Identity();
  double mass = kMasslessLinkMass;
  Eigen::Vector3d inertia = Eigen::Vector3d::Constant(kMasslessLinkInertia);
};

LinkFrame PrincipalFrame(const LinkDescription& link) {
  LinkFrame f;
  if (!link.inertial || link.inertial->mass <= 0) return f;
  f.mass = link.inertial->mass;
  f.X_LK.translation() = link.inertial->p_LCm;
  const Eigen::Matrix3d I = link.inertial->I_Cm_L;
  const Eigen::Matrix3d off = I - Eigen::Matrix3d(I.diagonal().asDiagonal());
  if (off.norm() <= 1e-12 * std::max(1e-12, I.norm())) {
    f.inertia = I.diagonal();
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    Eigen::Matrix3d R = eig.eigenvectors();
    if (R.determinant() < 0) R.col(2) = -R.col(2);
    f.X_LK.linear() = R;
    f.inertia = eig.eigenvalues();
  }
  f.inertia = f.inertia.cwiseMax(kMasslessLinkInertia);
  return f;
}

}  // namespace

struct RobotArticulation::Impl {
  PhysicsWorld* world = nullptr;
  const RobotDescription* description = nullptr;
  ArticulationConfig config;
  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<btMultiBodyJointMotor*> motors;  ///< per moving joint; null for a mimic joint
  std::vector<int> joint_link;                 ///< per moving joint: multibody link index
  std::vector<double> joint_effort;            ///< per moving joint [N m or N]
  /// Per moving joint: the joint index it mimics (-1 for an independent joint), and
  /// q = multiplier * q_leader + offset.
  std::vector<int> leader;
  std::vector<double> mimic_multiplier, mimic_offset;
  std::map<std::string, int> link_index;  ///< URDF link -> multibody link (-1 base)
  std::map<std::string, int> link_node;   ///< URDF link -> scene node
  std::vector<LinkFrame> frames;          ///< per multibody link + 1 (base first)
  std::vector<int> distal;                ///< multibody links beyond the F/T sensor
  std::vector<int> pad_links;
  int ft_frame_node = -1;
  std::vector<int> fingers;  ///< moving-joint indices of the finger joints

  const LinkFrame& Frame(int link) const { return frames[link + 1]; }
  int NodeOfCollider(const btCollisionObject* o) const { return o ? o->getUserIndex() : -1; }
  bool IsOurLink(const btCollisionObject* o, int* link) const {
    const auto* c = btMultiBodyLinkCollider::upcast(o);
    if (!c || c->m_multiBody != multibody.get()) return false;
    *link = c->m_link;
    return true;
  }
  Eigen::Vector3d PointVelocity(const btCollisionObject* o, const Eigen::Vector3d& p_W) const;
  void RefreshTransforms();
};

Eigen::Vector3d RobotArticulation::Impl::PointVelocity(const btCollisionObject* o,
                                                       const Eigen::Vector3d& p_W) const {
  if (const auto* c = btMultiBodyLinkCollider::upcast(o)) {
    const btMultiBody* mb = c->m_multiBody;
    btAlignedObjectArray<btVector3> omega, vel;
    omega.resize(mb->getNumLinks() + 1);
    vel.resize(mb->getNumLinks() + 1);
    mb->compTreeLinkVelocities(&omega[0], &vel[0]);
    const int k = c->m_link + 1;
    // compTreeLinkVelocities gives each link's velocities in the link's own frame
    const Eigen::Isometry3d X_WK = MultiBodyLinkPose(*mb, c->m_link);
    const Eigen::Vector3d w_W = X_WK.linear() * ToEigen(omega[k]);
    const Eigen::Vector3d v_W = X_WK.linear() * ToEigen(vel[k]);
    return v_W + w_W.cross(p_W - X_WK.translation());
  }
  if (const btRigidBody* body = btRigidBody::upcast(o)) {
    return ToEigen(body->getVelocityInLocalPoint(
        ToBullet(Eigen::Vector3d(p_W - ToEigen(body->getCenterOfMassPosition())))));
  }
  return Eigen::Vector3d::Zero();
}

void RobotArticulation::Impl::RefreshTransforms() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  multibody->forwardKinematics(world_to_local, local_origin);
  multibody->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

RobotArticulation::RobotArticulation(PhysicsWorld& world, int robot_index,
                                     const RobotDescription& description, ArticulationConfig config)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.world = &world;
  m.description = &description;
  m.config = std::move(config);
  const Scene& scene = world.scene();
  const RobotPlacement& placement = scene.robots().at(robot_index);
  BulletWorld& bullet = world.bullet();

  // which links become multibody links: the root, moving links and links with mass
  std::map<std::string, const LinkDescription*> links;
  for (const auto& l : description.links) links[l.name] = &l;
  std::map<std::string, const JointDescription*> joint_to;
  for (const auto& j : description.joints) joint_to[j.child_link] = &j;
  auto included = [&](const std::string& link) {
    auto j = joint_to.find(link);
    if (j == joint_to.end()) return true;
    if (j->second->type != JointType::kFixed) return true;
    const auto& in = links.at(link)->inertial;
    return in && in->mass > 0;
  };
  // depth-first order: parents before children, as Featherstone requires
  std::vector<std::string> order;
  std::vector<std::string> stack = {description.root_link};
  while (!stack.empty()) {
    const std::string name = stack.back();
    stack.pop_back();
    order.push_back(name);
    for (auto it = description.joints.rbegin(); it != description.joints.rend(); ++it) {
      if (it->parent_link == name) stack.push_back(it->child_link);
    }
  }
  // for every link: the included ancestor it rides on, and its pose in that ancestor's frame
  std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> carrier;
  for (const std::string& name : order) {
    auto j = joint_to.find(name);
    if (j == joint_to.end()) continue;
    const std::string& parent = j->second->parent_link;
    if (included(parent)) {
      carrier[name] = {parent, j->second->X_PJ};
    } else {
      const auto& up = carrier.at(parent);
      carrier[name] = {up.first, up.second * j->second->X_PJ};
    }
  }

  std::vector<std::string> members;
  for (const std::string& name : order) {
    if (included(name)) members.push_back(name);
  }
  const int n_links = static_cast<int>(members.size()) - 1;  // the root is the base
  m.frames.resize(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    m.link_index[members[k]] = static_cast<int>(k) - 1;
    m.frames[k] = PrincipalFrame(*links.at(members[k]));
  }
  const LinkFrame& base = m.frames[0];
  m.multibody = std::make_unique<btMultiBody>(n_links, base.mass, ToBullet(base.inertia),
                                              /*fixedBase=*/true, /*canSleep=*/false);
  btMultiBody& mb = *m.multibody;
  mb.setBaseWorldTransform(ToBullet(placement.X_WB * base.X_LK));
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setHasSelfCollision(false);

  for (int k = 0; k < n_links; ++k) {
    const std::string& name = members[k + 1];
    const JointDescription& joint = *joint_to.at(name);
    const auto& [parent_name, X_LpLc] = carrier.at(name);
    const int parent = m.link_index.at(parent_name);
    const LinkFrame& pf = m.Frame(parent);
    const LinkFrame& cf = m.Frame(k);
    // Featherstone wants the joint in terms of the two centre-of-mass frames Kp and Kc
    const Eigen::Isometry3d X_KpJ = pf.X_LK.inverse() * X_LpLc;  // J = Lc at zero position
    const Eigen::Matrix3d R_KcKp = (X_KpJ.linear() * cf.X_LK.linear()).transpose();
    const Eigen::Vector3d parent_com_to_pivot = X_KpJ.translation();
    const Eigen::Vector3d pivot_to_com = cf.X_LK.linear().transpose() * cf.X_LK.translation();
    const Eigen::Vector3d axis_Kc = cf.X_LK.linear().transpose() * joint.axis_J;
    const btQuaternion q_KcKp = ToBullet(Eigen::Quaterniond(R_KcKp));
    switch (joint.type) {
      case JointType::kFixed:
        mb.setupFixed(k, cf.mass, ToBullet(cf.inertia), parent, q_KcKp,
                      ToBullet(parent_com_to_pivot), ToBullet(pivot_to_com));
        break;
      case JointType::kRevolute:
      case JointType::kContinuous:
        mb.setupRevolute(k, cf.mass, ToBullet(cf.inertia), parent, q_KcKp, ToBullet(axis_Kc),
                         ToBullet(parent_com_to_pivot), ToBullet(pivot_to_com), true);
        break;
      case JointType::kPrismatic:
        mb.setupPrismatic(k, cf.mass, ToBullet(cf.inertia), parent, q_KcKp, ToBullet(axis_Kc),
                          ToBullet(parent_com_to_pivot), ToBullet(pivot_to_com), true);
        break;
    }
    mb.getLink(k).m_jointDamping = joint.damping;
    mb.getLink(k).m_jointFriction = joint.friction;
    // Bullet keeps the pointers: the description's strings outlive the multibody, `members` not
    mb.getLink(k).m_linkName = links.at(name)->name.c_str();
    mb.getLink(k).m_jointName = joint.name.c_str();
  }
  mb.finalizeMultiDof();
  bullet.world().addMultiBody(&mb);

  // colliders: every collision geometry of a member link, and of the mount links riding on it
  std::map<int, std::vector<std::pair<const GeometryDescription*, Eigen::Isometry3d>>> geoms;
  for (const std::string& name : order) {
    const int owner =
        included(name) ? m.link_index.at(name) : m.link_index.at(carrier.at(name).first);
    const Eigen::Isometry3d X_OwnerL =
        included(name) ? Eigen::Isometry3d::Identity() : carrier.at(name).second;
    for (const auto& g : links.at(name)->collisions)
      geoms[owner].emplace_back(&g, X_OwnerL * g.X_LG);
  }
  MeshCache meshes;
  std::vector<Shape> shapes;  // kept alive while the Bullet shapes are built
  for (auto& [link, list] : geoms) {
    const LinkFrame& f = m.Frame(link);
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& [g, X_LG] : list) {
      shapes.push_back(ShapeFromUrdfGeometry(*g, meshes));
      compound->addChildShape(
          ToBullet(Eigen::Isometry3d(f.X_LK.inverse() * X_LG)),
          MakeMovingShape(shapes.back(), world.config().collision_margin_m, bullet));
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, link);
    collider->setCollisionShape(bullet.Own(std::move(compound)));
    collider->setFriction(1.0);
    collider->setCollisionFlags(collider->getCollisionFlags() |
                                btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    const std::string& name = members[link + 1];
    const std::string node_name = m.config.prefix + name;
    collider->setUserIndex(scene.Find(node_name).value_or(-1));
    // the base is fixed: it collides like static geometry
    const bool is_base = link < 0;
    bullet.world().addCollisionObject(
        collider.get(),
        is_base ? btBroadphaseProxy::StaticFilter : btBroadphaseProxy::DefaultFilter,
        is_base ? btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter
                : btBroadphaseProxy::AllFilter);
    if (is_base) {
      mb.setBaseCollider(collider.get());
    } else {
      mb.getLink(link).m_collider = collider.get();
    }
    m.colliders.push_back(std::move(collider));
  }

  // motors and limits for the moving joints, in URDF document order; a mimic joint has no
  // motor of its own: a gear constraint couples it to its leader, as a linkage or a cable does
  for (const auto& joint : description.joints) {
    if (joint.type == JointType::kFixed) continue;
    const int link = m.link_index.at(joint.child_link);
    double effort = joint.limits.effort;
    if (!(effort > 0) || !std::isfinite(effort)) effort = m.config.default_effort;
    if (joint.mimic_joint.empty()) {
      auto motor = std::make_unique<btMultiBodyJointMotor>(&mb, link, 0.0, effort * world.dt());
      m.motors.push_back(motor.get());
      bullet.world().addMultiBodyConstraint(motor.get());
      m.constraints.push_back(std::move(motor));
    } else {
      m.motors.push_back(nullptr);
    }
    if (joint.type != JointType::kContinuous && std::isfinite(joint.limits.lower) &&
        std::isfinite(joint.limits.upper)) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, link, joint.limits.lower,
                                                                     joint.limits.upper);
      bullet.world().addMultiBodyConstraint(limit.get());
      m.constraints.push_back(std::move(limit));
    }
    m.joint_link.push_back(link);
    m.joint_effort.push_back(effort);
    m.mimic_multiplier.push_back(joint.mimic_multiplier);
    m.mimic_offset.push_back(joint.mimic_offset);
    joint_names_.push_back(joint.name);
  }
  for (const auto& joint : description.joints) {
    if (joint.type == JointType::kFixed) continue;
    const int follower = *JointIndex(joint.name);
    m.leader.push_back(joint.mimic_joint.empty() ? -1 : *JointIndex(joint.mimic_joint));
    if (m.leader.back() < 0) continue;
    // the row is qdot_A + ratio * qdot_B = 0 with A the follower and B the leader; its position
    // error q_A + ratio * q_B - offset is corrected at the solver's ERP
    const int leader_link = m.joint_link[m.leader.back()];
    auto gear = std::make_unique<btMultiBodyGearConstraint>(
        &mb, m.joint_link[follower], &mb, leader_link, btVector3(0, 0, 0), btVector3(0, 0, 0),
        btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
    gear->setGearRatio(-joint.mimic_multiplier);
    gear->setRelativePositionTarget(joint.mimic_offset);
    gear->setErp(1.0);
    // a rigid linkage: it may carry far more than either joint's drive
    gear->setMaxAppliedImpulse(kMimicCouplingEffortFactor * m.joint_effort[follower] * world.dt());
    bullet.world().addMultiBodyConstraint(gear.get());
    m.constraints.push_back(std::move(gear));
  }

  // scene nodes follow their links
  for (const auto& l : description.links) {
    auto node = scene.Find(m.config.prefix + l.name);
    if (!node) continue;
    m.link_node[l.name] = *node;
    if (included(l.name)) {
      const int link = m.link_index.at(l.name);
      bullet.node_driver[*node] = {nullptr, &mb, link, m.Frame(link).X_LK.inverse()};
      bullet.tracked.push_back({*node, nullptr, m.Frame(link).X_LK, m.Frame(link).mass});
    }
  }

  // the sensors
  for (const std::string& pad : m.config.pad_links) {
    auto it = m.link_index.find(pad);
    if (it != m.link_index.end()) m.pad_links.push_back(it->second);
  }
  for (const std::string& f : m.config.finger_joints) {
    if (auto j = JointIndex(f)) m.fingers.push_back(*j);
  }
  if (auto it = m.link_index.find(m.config.ft_link); it != m.link_index.end()) {
    // the F/T link and all multibody links below it carry the tool
    std::vector<bool> beyond(n_links, false);
    for (int k = it->second; k < n_links; ++k) {
      const int parent = mb.getParent(k);
      beyond[k] = k == it->second || (parent >= 0 && beyond[parent]);
      if (beyond[k]) m.distal.push_back(k);
    }
  }
  if (m.config.ft_frame.empty()) {
  } else if (auto node = scene.Find(m.config.prefix + m.config.ft_frame)) {
    m.ft_frame_node = *node;
  }
  m.RefreshTransforms();
  world.SyncWorldPoses();
}

RobotArticulation::~RobotArticulation() {
  Impl& m = *impl_;
  btMultiBodyDynamicsWorld& w = m.world->bullet().world();
  for (auto& c : m.constraints) w.removeMultiBodyConstraint(c.get());
  for (auto& c : m.colliders) w.removeCollisionObject(c.get());
  w.removeMultiBody(m.multibody.get());
  // the world's node drivers point at this multibody: detach them
  for (auto& d : m.world->bullet().node_driver) {
    if (d.multibody == m.multibody.get()) d = NodeDriver{};
  }
}

std::optional<int> RobotArticulation::JointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < joint_names_.size(); ++i) {
    if (joint_names_[i] == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> RobotArticulation::LinkNode(const std::string& link) const {
  auto it = impl_->link_node.find(link);
  if (it == impl_->link_node.end()) return std::nullopt;
  return it->second;
}

Eigen::VectorXd RobotArticulation::positions() const {
  Eigen::VectorXd q(num_joints());
  for (int i = 0; i < num_joints(); ++i) q[i] = impl_->multibody->getJointPos(impl_->joint_link[i]);
  return q;
}

Eigen::VectorXd RobotArticulation::velocities() const {
  Eigen::VectorXd v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = impl_->multibody->getJointVel(impl_->joint_link[i]);
  return v;
}

void RobotArticulation::ResetPositions(const Eigen::VectorXd& q) {
  if (q.size() != num_joints()) throw std::invalid_argument("ResetPositions: wrong size");
  const Impl& m = *impl_;
  Eigen::VectorXd q_at = q;
  for (int i = 0; i < num_joints(); ++i) {
    if (m.leader[i] >= 0) q_at[i] = m.mimic_multiplier[i] * q[m.leader[i]] + m.mimic_offset[i];
    m.multibody->setJointPos(m.joint_link[i], q_at[i]);
    m.multibody->setJointVel(m.joint_link[i], 0.0);
  }
  impl_->RefreshTransforms();
  impl_->world->SyncWorldPoses();
  CommandPositions(q_at, Eigen::VectorXd::Zero(num_joints()));
}

void RobotArticulation::CommandJoint(int joint, double q, double v, double max_effort) {
  btMultiBodyJointMotor* motor = impl_->motors.at(joint);
  if (!motor) {
    throw std::invalid_argument("CommandJoint: joint '" + joint_names_[joint] + "' mimics '" +
                                joint_names_[impl_->leader[joint]] + "': command that joint");
  }
  motor->setPositionTarget(q, impl_->config.position_gain);
  motor->setVelocityTarget(v, impl_->config.velocity_gain);
  motor->setMaxAppliedImpulse(std::min(max_effort, impl_->joint_effort[joint]) *
                              impl_->world->dt());
}

void RobotArticulation::CommandPositions(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  for (int i = 0; i < num_joints(); ++i) {
    if (impl_->motors[i]) CommandJoint(i, q[i], v[i], impl_->joint_effort[i]);
  }
}

void RobotArticulation::CommandVelocities(const Eigen::VectorXd& v) {
  for (int i = 0; i < num_joints(); ++i) {
    btMultiBodyJointMotor* motor = impl_->motors[i];
    if (!motor) continue;
    motor->setPositionTarget(0.0, 0.0);
    motor->setVelocityTarget(v[i], impl_->config.velocity_gain);
    motor->setMaxAppliedImpulse(impl_->joint_effort[i] * impl_->world->dt());
  }
}

void RobotArticulation::CommandGripper(double width_m, double max_force_N) {
  const Impl& m = *impl_;
  for (const int f : m.fingers) {
    if (m.leader[f] >= 0) continue;
    // by virtual work, a drive that also moves coupled fingers needs (1 + their multipliers)
    // times the force each pad is to press with
    double share = 1.0;
    for (const int g : m.fingers) {
      if (m.leader[g] == f) share += std::abs(m.mimic_multiplier[g]);
    }
    CommandJoint(f, 0.5 * width_m, 0.0, share * max_force_N);
  }
}

double RobotArticulation::gripper_width() const {
  double w = 0.0;
  for (const int f : impl_->fingers) w += impl_->multibody->getJointPos(impl_->joint_link[f]);
  return w;
}

Wrench RobotArticulation::ForceTorque() const {
  const Impl& m = *impl_;
  Wrench out;
  if (m.distal.empty() || m.ft_frame_node < 0) return out;
  const Eigen::Isometry3d& X_WS = m.world->world_pose(m.ft_frame_node);
  Eigen::Vector3d F_W = Eigen::Vector3d::Zero(), T_W = Eigen::Vector3d::Zero();
  auto is_distal = [&](const btCollisionObject* o) {
    int link;
    if (!m.IsOurLink(o, &link)) return false;
    return std::find(m.distal.begin(), m.distal.end(), link) != m.distal.end();
  };
  // weight of the tool at its links' centres of mass
  const Eigen::Vector3d g = m.world->scene().gravity();
  for (const int k : m.distal) {
    const Eigen::Vector3d p = MultiBodyLinkPose(*m.multibody, k).translation();
    F_W += m.Frame(k).mass * g;
    T_W += (p - X_WS.translation()).cross(m.Frame(k).mass * g);
  }
  // contact forces of the last step on the tool from everything that is not the tool
  btDispatcher* dispatcher = m.world->bullet().world().getDispatcher();
  const double dt = m.world->dt();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    const bool a = is_distal(manifold->getBody0()), b = is_distal(manifold->getBody1());
    if (a == b) continue;
    const double sign = a ? 1.0 : -1.0;  // impulses act on body 0 along +normal
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& pt = manifold->getContactPoint(c);
      const Eigen::Vector3d J = ToEigen(pt.m_normalWorldOnB) * pt.getAppliedImpulse() +
                                ToEigen(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                                ToEigen(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2;
      const Eigen::Vector3d f = sign * J / dt;
      const Eigen::Vector3d p = ToEigen(a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      F_W += f;
      T_W += (p - X_WS.translation()).cross(f);
    }
  }
  out.force_S = X_WS.linear().transpose() * F_W;
  out.torque_S = X_WS.linear().transpose() * T_W;
  return out;
}

std::vector<PadReading> RobotArticulation::Pads() const {
  const Impl& m = *impl_;
  std::vector<PadReading> out(m.pad_links.size());
  btDispatcher* dispatcher = m.world->bullet().world().getDispatcher();
  const double dt = m.world->dt();
  for (std::size_t p = 0; p < m.pad_links.size(); ++p) {
    double best = 0.0, slip_weighted = 0.0;
    std::map<int, double> by_node;
    for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
      int link;
      const btCollisionObject* other = nullptr;
      const btCollisionObject* pad = nullptr;
      if (m.IsOurLink(manifold->getBody0(), &link) && link == m.pad_links[p]) {
        pad = manifold->getBody0();
        other = manifold->getBody1();
      } else if (m.IsOurLink(manifold->getBody1(), &link) && link == m.pad_links[p]) {
        pad = manifold->getBody1();
        other = manifold->getBody0();
      } else {
        continue;
      }
      const auto* pad_collider = btMultiBodyLinkCollider::upcast(pad);
      out[p].X_WP = MultiBodyLinkPose(*pad_collider->m_multiBody, pad_collider->m_link);
      const Eigen::Isometry3d X_PW = out[p].X_WP.inverse();
      for (int c = 0; c < manifold->getNumContacts(); ++c) {
        const btManifoldPoint& pt = manifold->getContactPoint(c);
        const double f = pt.getAppliedImpulse() / dt;
        if (f <= 0) continue;
        const Eigen::Vector3d n = ToEigen(pt.m_normalWorldOnB);
        const Eigen::Vector3d x =
            0.5 * (ToEigen(pt.getPositionWorldOnA()) + ToEigen(pt.getPositionWorldOnB()));
        const Eigen::Vector3d dv = m.PointVelocity(other, x) - m.PointVelocity(pad, x);
        const Eigen::Vector3d tangential = dv - dv.dot(n) * n;
        out[p].normal_force_N += f;
        out[p].contacts.push_back({X_PW * x, f});
        slip_weighted += f * tangential.norm();
        by_node[m.NodeOfCollider(other)] += f;
      }
    }
    if (out[p].normal_force_N > 0) out[p].slip_mps = slip_weighted / out[p].normal_force_N;
    for (const auto& [node, f] : by_node) {
      if (f > best && node >= 0) {
        best = f;
        out[p].touching = m.world->scene().node(node).name;
      }
    }
  }
  return out;
}

std::vector<RobotContact> RobotArticulation::Contacts() const {
  const Impl& m = *impl_;
  btDispatcher* dispatcher = m.world->bullet().world().getDispatcher();
  const double dt = m.world->dt();
  std::map<std::pair<int, int>, double> force;  // (multibody link, node) -> N
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    int link0 = 0, link1 = 0;
    const bool ours0 = m.IsOurLink(manifold->getBody0(), &link0);
    const bool ours1 = m.IsOurLink(manifold->getBody1(), &link1);
    if (ours0 == ours1) continue;  // nothing of ours, or the robot touching itself
    const int link = ours0 ? link0 : link1;
    const int node = m.NodeOfCollider(ours0 ? manifold->getBody1() : manifold->getBody0());
    if (node < 0) continue;
    double f = 0.0;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      f +=
          std::max(0.0, static_cast<double>(manifold->getContactPoint(c).getAppliedImpulse())) / dt;
    }
    if (f > 0) force[{link, node}] += f;
  }
  std::map<int, std::string> link_name;
  for (const auto& [name, index] : m.link_index) link_name.emplace(index, name);
  std::vector<RobotContact> out;
  for (const auto& [key, f] : force) {
    RobotContact c;
    c.link = link_name.count(key.first) ? link_name.at(key.first) : std::to_string(key.first);
    c.node = m.world->scene().node(key.second).name;
    c.tool = std::find(m.distal.begin(), m.distal.end(), key.first) != m.distal.end();
    c.normal_force_N = f;
    out.push_back(std::move(c));
  }
  return out;
}

ArticulationConfig ConfigFromSensors(const RobotPlacement& robot) {
  ArticulationConfig config;
  config.prefix = robot.prefix;
  config.pad_links = robot.sensors.tactile_pads;
  config.finger_joints = robot.sensors.finger_joints;
  config.ft_link = robot.sensors.force_torque_link;
  config.ft_frame = robot.sensors.force_torque_frame;
  return config;
}

std::vector<std::unique_ptr<RobotArticulation>> PlaceSceneRobots(PhysicsWorld& world) {
  const Scene& scene = world.scene();
  std::vector<std::unique_ptr<RobotArticulation>> robots;
  for (int r = 0; r < static_cast<int>(scene.robots().size()); ++r) {
    robots.push_back(std::make_unique<RobotArticulation>(world, r, *scene.robots()[r].description,
                                                         ConfigFromSensors(scene.robots()[r])));
    robots.back()->ResetPositions(Eigen::VectorXd::Zero(robots.back()->num_joints()));
  }
  return robots;
}

}  // namespace kitchensim::sim

namespace kitchensim::sim {

bool RobotArticulation::IsFingerJoint(int joint) const {
  return std::find(impl_->fingers.begin(), impl_->fingers.end(), joint) != impl_->fingers.end();
}

std::optional<Eigen::Isometry3d> RobotArticulation::ForceTorqueFramePose() const {
  if (impl_->ft_frame_node < 0) return std::nullopt;
  return impl_->world->world_pose(impl_->ft_frame_node);
}

}  // namespace kitchensim::sim
