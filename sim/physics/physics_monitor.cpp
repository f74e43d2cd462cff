#include "sim/physics/physics_monitor.h"

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

#include "common/message_text.h"
#include "sim/physics/bullet_conversions.h"
#include "sim/physics/bullet_world.h"
#include "sim/physics/physics_world.h"

namespace kitchensim::sim {
namespace {

// The box around the scene's static geometry at its initial poses: floor, walls, furniture.
std::optional<Eigen::AlignedBox3d> StaticBounds(const Scene& scene) {
  Eigen::AlignedBox3d box;
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    const SceneNode& n = scene.node(i);
    if (!n.shape || n.robot >= 0) continue;
    const int owner = scene.BodyOwner(i);
    if (owner >= 0 && scene.node(owner).body->type != BodySpec::Type::kStatic) continue;
    const Eigen::Isometry3d& X_WN = scene.initial_world_poses()[i];
    for (const Eigen::Vector3d& p : n.shape->Tessellate().vertices) box.extend(X_WN * p);
  }
  if (box.isEmpty()) return std::nullopt;
  return box;
}

std::string Point(const Eigen::Vector3d& p) {
  return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ", " + FormatNumber(p.z()) +
         ") m";
}

// Kinetic plus potential energy of a rigid body [J].
double Energy(const btRigidBody& body, double mass_kg, const Eigen::Vector3d& g_W) {
  const Eigen::Vector3d v = ToEigen(body.getLinearVelocity());
  const Eigen::Vector3d w_W = ToEigen(body.getAngularVelocity());
  const Eigen::Vector3d w_C = ToEigen(body.getWorldTransform().getBasis()).transpose() * w_W;
  const Eigen::Vector3d I_C = ToEigen(body.getLocalInertia());
  const Eigen::Vector3d p_W = ToEigen(body.getCenterOfMassPosition());
  return 0.5 * mass_kg * v.squaredNorm() + 0.5 * I_C.dot(w_C.cwiseProduct(w_C)) -
         mass_kg * g_W.dot(p_W);
}

}  // namespace

const char* PhysicsFault::kind_name() const {
  switch (kind) {
    case Kind::kNonFinitePose:
      return "non_finite_pose";
    case Kind::kBelowFloor:
      return "below_floor";
    case Kind::kOutsideRoom:
      return "outside_room";
    case Kind::kTooFast:
      return "too_fast";
    case Kind::kEnergyGain:
      return "energy_gain";
    case Kind::kJointBeyondLimit:
      return "joint_beyond_limit";
  }
  return "?";
}

PhysicsMonitor::PhysicsMonitor(const PhysicsWorld& world, const PhysicsLimits& limits)
    : world_(world), limits_(limits), room_(StaticBounds(world.scene())) {
  const BulletWorld& bullet = world.bullet();
  for (int k = 0; k < static_cast<int>(bullet.bodies.size()); ++k) {
    if (!bullet.bodies[k].kinematic && bullet.bodies[k].mass_kg > 0) dynamic_bodies_.push_back(k);
  }
  energy_J_.assign(bullet.bodies.size(), std::nan(""));
  driven_.assign(bullet.bodies.size(), 0);
}

std::optional<PhysicsFault> PhysicsMonitor::Check() {
  if (auto fault = CheckBodies()) return fault;
  if (auto fault = CheckRobots()) return fault;
  return CheckEnergy();
}

std::optional<PhysicsFault> PhysicsMonitor::CheckBodies() {
  const BulletWorld& bullet = world_.bullet();
  const Scene& scene = world_.scene();
  const double t = world_.time();
  // every node that physics moves: bodies and robot links
  for (std::size_t i = 0; i < bullet.node_driver.size(); ++i) {
    const NodeDriver& d = bullet.node_driver[i];
    if (!d.object && !d.multibody) continue;
    const Eigen::Isometry3d& X_WN = world_.world_pose(static_cast<int>(i));
    if (!X_WN.matrix().allFinite()) {
      return PhysicsFault{PhysicsFault::Kind::kNonFinitePose,
                          t,
                          scene.node(static_cast<int>(i)).name,
                          0.0,
                          Eigen::Vector3d::Zero(),
                          "the pose of " + scene.node(static_cast<int>(i)).name +
                              " is no longer finite (the solver diverged)"};
    }
  }
  for (const int k : dynamic_bodies_) {
    const BulletBody& b = bullet.bodies[k];
    if (!b.enabled) continue;
    const std::string& name = scene.node(b.node).name;
    const Eigen::Vector3d p_W = ToEigen(b.body->getCenterOfMassPosition());
    const double speed = b.body->getLinearVelocity().length();
    if (!(speed <= limits_.max_speed_mps)) {
      return PhysicsFault{PhysicsFault::Kind::kTooFast,
                          t,
                          name,
                          speed,
                          p_W,
                          name + " moves at " + FormatNumber(speed) + " m/s, above the limit of " +
                              FormatNumber(limits_.max_speed_mps) + " m/s"};
    }
    const double spin = b.body->getAngularVelocity().length();
    if (!(spin <= limits_.max_angular_speed_radps)) {
      return PhysicsFault{PhysicsFault::Kind::kTooFast,
                          t,
                          name,
                          spin,
                          p_W,
                          name + " spins at " + FormatNumber(spin) + " rad/s, above the limit of " +
                              FormatNumber(limits_.max_angular_speed_radps) + " rad/s"};
    }
    if (room_) {
      const double floor_z = room_->min().z() - limits_.floor_margin_m;
      if (p_W.z() < floor_z) {
        return PhysicsFault{
            PhysicsFault::Kind::kBelowFloor,
            t,
            name,
            p_W.z(),
            p_W,
            name + " is below the floor: its centre of mass at z = " + FormatNumber(p_W.z()) +
                " m, the floor's underside at z = " + FormatNumber(room_->min().z()) + " m"};
      }
      const double outside = room_->exteriorDistance(p_W);
      if (outside > limits_.room_margin_m) {
        return PhysicsFault{PhysicsFault::Kind::kOutsideRoom,
                            t,
                            name,
                            outside,
                            p_W,
                            name + " left the room: at " + Point(p_W) + ", " +
                                FormatNumber(outside) +
                                " m outside the box of the room's static "
                                "geometry (allowed: " +
                                FormatNumber(limits_.room_margin_m) + " m)"};
      }
    }
  }
  return std::nullopt;
}

std::optional<PhysicsFault> PhysicsMonitor::CheckRobots() {
  const btMultiBodyDynamicsWorld& w = world_.bullet().world();
  const Scene& scene = world_.scene();
  const double t = world_.time();
  // the scene node of a multibody link (its collider's), for the fault's subject
  const auto link_node = [&](const btMultiBody& mb, int link) {
    const btMultiBodyLinkCollider* c = mb.getLink(link).m_collider;
    const int node = c ? c->getUserIndex() : -1;
    if (node >= 0) return scene.node(node).name;
    const char* name = mb.getLink(link).m_linkName;
    return std::string(name ? name : "?");
  };
  // every joint limit an articulation enforces
  for (int i = 0; i < w.getNumMultiBodyConstraints(); ++i) {
    const btMultiBodyConstraint* constraint = w.getMultiBodyConstraint(i);
    if (constraint->getConstraintType() != MULTIBODY_CONSTRAINT_LIMIT) continue;
    const auto* limit = static_cast<const btMultiBodyJointLimitConstraint*>(constraint);
    // getMultiBodyA has no const overload; the body is only read
    const btMultiBody& mb = *const_cast<btMultiBodyJointLimitConstraint*>(limit)->getMultiBodyA();
    const int link = limit->getLinkA();
    const btMultibodyLink& joint = mb.getLink(link);
    const double q = mb.getJointPos(link);
    const double lower = limit->getLowerBound(), upper = limit->getUpperBound();
    const double beyond = std::max(lower - q, q - upper);
    const bool prismatic = joint.m_jointType == btMultibodyLink::ePrismatic;
    // a pointer: the name is only spelled out for a fault, off the per-step path
    const char* name = joint.m_jointName ? joint.m_jointName : "?";
    const double margin = prismatic ? limits_.joint_limit_margin_m : limits_.joint_limit_margin_rad;
    if (!(beyond <= margin)) {
      const char* unit = prismatic ? " m" : " rad";
      return PhysicsFault{PhysicsFault::Kind::kJointBeyondLimit,
                          t,
                          link_node(mb, link),
                          beyond,
                          MultiBodyLinkPose(mb, link).translation(),
                          std::string("robot joint ") + name + " is at " + FormatNumber(q) + unit +
                              ", " + FormatNumber(beyond) + unit + " beyond its limits [" +
                              FormatNumber(lower) + ", " + FormatNumber(upper) + "]" + unit +
                              " (allowed: " + FormatNumber(margin) + unit +
                              "): it broke through its stop"};
    }
    // the joint's rate against the speed limits of a body: the link moves or spins that fast
    // relative to its parent (the drives give at most 3.14 rad/s and 0.1 m/s)
    const double rate = std::abs(mb.getJointVel(link));
    const double rate_limit = prismatic ? limits_.max_speed_mps : limits_.max_angular_speed_radps;
    if (!(rate <= rate_limit)) {
      const char* unit = prismatic ? " m/s" : " rad/s";
      return PhysicsFault{PhysicsFault::Kind::kTooFast,
                          t,
                          link_node(mb, link),
                          rate,
                          MultiBodyLinkPose(mb, link).translation(),
                          std::string("robot joint ") + name + " moves at " + FormatNumber(rate) +
                              unit + ", above the limit of " + FormatNumber(rate_limit) + unit};
    }
  }
  return std::nullopt;
}

std::optional<PhysicsFault> PhysicsMonitor::CheckEnergy() {
  const BulletWorld& bullet = world_.bullet();
  const Scene& scene = world_.scene();
  // driven bodies: touched by a robot link or a kinematic body, or by a driven body
  std::fill(driven_.begin(), driven_.end(), 0);
  const auto body_of = [&](const btCollisionObject* o) {
    const int node = o->getUserIndex();
    return node >= 0 ? bullet.body_of_node[node] : -1;
  };
  const auto is_actor = [&](const btCollisionObject* o) {
    const int node = o->getUserIndex();
    if (node < 0) return false;
    if (scene.node(node).robot >= 0) return true;
    const int k = bullet.body_of_node[node];
    return k >= 0 && bullet.bodies[k].kinematic;
  };
  const btDispatcher* dispatcher = bullet.world().getDispatcher();
  const int manifolds = dispatcher->getNumManifolds();
  bool changed = true;
  for (int pass = 0; changed && pass <= static_cast<int>(dynamic_bodies_.size()); ++pass) {
    changed = false;
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold =
          const_cast<btDispatcher*>(dispatcher)->getManifoldByIndexInternal(m);
      if (manifold->getNumContacts() == 0) continue;
      const btCollisionObject* o0 = manifold->getBody0();
      const btCollisionObject* o1 = manifold->getBody1();
      const int k0 = body_of(o0), k1 = body_of(o1);
      const bool d0 = is_actor(o0) || (k0 >= 0 && driven_[k0]);
      const bool d1 = is_actor(o1) || (k1 >= 0 && driven_[k1]);
      if (d0 && k1 >= 0 && !driven_[k1]) {
        driven_[k1] = 1;
        changed = true;
      }
      if (d1 && k0 >= 0 && !driven_[k0]) {
        driven_[k0] = 1;
        changed = true;
      }
    }
  }

  const Eigen::Vector3d g_W = scene.gravity();
  const long step = world_.step_count();
  const Eigen::Vector3d floor_W(0, 0, room_ ? room_->min().z() : 0.0);
  double change = 0.0;
  double total = 0.0;
  std::string gainer;
  double largest_gain = 0.0;
  for (const int k : dynamic_bodies_) {
    const BulletBody& b = bullet.bodies[k];
    // placed between the last check and this one: the jump is the disturbance's, not physics'
    const bool counted = b.enabled && !driven_[k] && b.placed_at_step < step - 1;
    const double e = counted ? Energy(*b.body, b.mass_kg, g_W) : std::nan("");
    if (counted && !std::isnan(energy_J_[k])) {
      const double gain = e - energy_J_[k];
      change += gain;
      if (gain > largest_gain) {
        largest_gain = gain;
        gainer = scene.node(b.node).name;
      }
    }
    // the total with the potential energy counted from the floor, for the allowance
    if (counted) total += e + b.mass_kg * g_W.dot(floor_W);
    energy_J_[k] = e;
  }
  energy_sum_J_ += change;
  energy_low_J_ = std::min(energy_low_J_, energy_sum_J_);
  energy_high_J_ = std::max(energy_high_J_, std::abs(total));
  const double gained = energy_sum_J_ - energy_low_J_;
  const double allowed = limits_.energy_gain_J + limits_.energy_gain_fraction * energy_high_J_;
  if (!(gained <= allowed)) {
    const int node = gainer.empty() ? -1 : *scene.Find(gainer);
    return PhysicsFault{
        PhysicsFault::Kind::kEnergyGain,
        world_.time(),
        gainer,
        gained,
        node >= 0 ? Eigen::Vector3d(world_.world_pose(node).translation())
                  : Eigen::Vector3d::Zero(),
        "the bodies nothing drives gained " + FormatNumber(gained) +
            " J of energy without work done on them (allowed: " + FormatNumber(allowed) + " J)" +
            (gainer.empty() ? std::string() : "; the largest gain: " + gainer)};
  }
  return std::nullopt;
}

}  // namespace kitchensim::sim
