#include "sim/physics/physics_world.h"

#include <algorithm>
#include <cassert>
#include <map>
#include <stdexcept>

#include "sim/physics/bullet_conversions.h"
#include "sim/physics/bullet_world.h"
#include "sim/physics/collision_shapes.h"

namespace kitchensim::sim {
namespace {

// The shapes that ride on body node `owner`, with their poses in the owner's frame.
std::vector<std::pair<const Shape*, Eigen::Isometry3d>> AttachedShapes(const Scene& scene,
                                                                       int owner) {
  std::vector<std::pair<const Shape*, Eigen::Isometry3d>> parts;
  const Eigen::Isometry3d X_NW = scene.initial_world_poses()[owner].inverse();
  for (int j = owner; j < static_cast<int>(scene.nodes().size()); ++j) {
    const SceneNode& n = scene.node(j);
    if (!n.shape || scene.BodyOwner(j) != owner) continue;
    parts.emplace_back(&*n.shape, X_NW * scene.initial_world_poses()[j]);
  }
  return parts;
}

bool IsIdentity(const Eigen::Isometry3d& X) {
  return X.matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-12);
}

// Continuous collision detection for a moving body: when it moves more than its inscribed
// radius (the distance from its centre of mass to the nearest face of its bounding box) in one
// step, a sphere is swept from where it was to where it would be and the body is stopped at the
// first surface it meets, so that a small fast body (a mug falling at 10 m/s at 30 Hz moves 33
// cm a step) cannot pass through a thin shelf between two discrete collision checks. The sphere
// is 90 % of the inscribed radius, as Bullet's examples size it: inside the body, so that it
// never hits before the body does, and large, so that the stopped body overlaps the surface by
// little more than a margin. Bullet does this itself for convex shapes (its motion threshold and
// swept-sphere radius); for compound shapes (a mug with its handle, any body whose centre of
// mass is off its shape's origin) Bullet skips it, and PhysicsWorld::Step sweeps the same sphere.
void SetContinuousCollision(BulletBody& b,
                            const std::vector<std::pair<const Shape*, Eigen::Isometry3d>>& parts) {
  Eigen::AlignedBox3d box;
  for (const auto& [shape, X_NS] : parts) {
    for (const Eigen::Vector3d& p : shape->Tessellate().vertices) box.extend(X_NS * p);
  }
  const Eigen::Vector3d p_NC = b.X_NC.translation();
  if (box.isEmpty() || !box.contains(p_NC)) return;
  const double inscribed = std::min((p_NC - box.min()).minCoeff(), (box.max() - p_NC).minCoeff());
  if (!(inscribed > 0)) return;
  b.ccd_threshold_m = inscribed;
  b.ccd_radius_m = 0.9 * inscribed;
  b.body->setCcdMotionThreshold(static_cast<btScalar>(b.ccd_threshold_m));
  b.body->setCcdSweptSphereRadius(static_cast<btScalar>(b.ccd_radius_m));
}

// The first surface a swept sphere meets while moving into it: not the body itself, nothing
// without contact response, nothing it moves away from (a resting contact).
class ApproachedSurface : public btCollisionWorld::ClosestConvexResultCallback {
 public:
  ApproachedSurface(const btCollisionObject& me, const btVector3& from, const btVector3& to)
      : ClosestConvexResultCallback(from, to), me_(&me) {
    m_collisionFilterGroup = me.getBroadphaseHandle()->m_collisionFilterGroup;
    m_collisionFilterMask = me.getBroadphaseHandle()->m_collisionFilterMask;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    const auto* other = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    return other != me_ && other->hasContactResponse() &&
           ClosestConvexResultCallback::needsCollision(proxy);
  }
  btScalar addSingleResult(btCollisionWorld::LocalConvexResult& result,
                           bool normal_in_world) override {
    if (result.m_hitCollisionObject == me_) return 1;
    const btVector3 n_W =
        normal_in_world
            ? result.m_hitNormalLocal
            : result.m_hitCollisionObject->getWorldTransform().getBasis() * result.m_hitNormalLocal;
    if (n_W.dot(m_convexToWorld - m_convexFromWorld) >= 0) return 1;
    return ClosestConvexResultCallback::addSingleResult(result, normal_in_world);
  }

 private:
  const btCollisionObject* me_;
};

}  // namespace

PhysicsWorld::PhysicsWorld(const Scene& scene, const PhysicsConfig& config)
    : scene_(scene), config_(config), bullet_(std::make_unique<BulletWorld>()) {
  if (!(config_.rate_hz > 0)) throw std::invalid_argument("physics rate must be positive");
  btMultiBodyDynamicsWorld& world = bullet_->world();
  world.setGravity(ToBullet(scene.gravity()));
  world.getSolverInfo().m_numIterations = config_.solver_iterations;  // until Step() chooses

  const int n_nodes = static_cast<int>(scene.nodes().size());
  bullet_->body_of_node.assign(n_nodes, -1);
  bullet_->node_driver.assign(n_nodes, {});
  for (int i = 0; i < n_nodes; ++i) {
    const SceneNode& node = scene.node(i);
    if (node.robot >= 0) continue;  // robot links belong to their multibody
    const Eigen::Isometry3d& X_WN = scene.initial_world_poses()[i];

    if (!node.body) {
      // static geometry without a body anywhere above it
      if (!node.shape || scene.BodyOwner(i) >= 0) continue;
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(MakeStaticShape(*node.shape, config_.collision_margin_m, *bullet_));
      object->setWorldTransform(ToBullet(X_WN));
      object->setUserIndex(i);
      object->setFriction(0.6);
      world.addCollisionObject(object.get(), btBroadphaseProxy::StaticFilter,
                               btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
      bullet_->static_objects.push_back(std::move(object));
      continue;
    }

    const BodySpec& spec = *node.body;
    const auto parts = AttachedShapes(scene, i);
    if (parts.empty()) continue;  // a body without geometry does not collide
    BulletBody b;
    b.node = i;
    const bool dynamic = spec.type == BodySpec::Type::kDynamic;
    b.kinematic = spec.type == BodySpec::Type::kKinematic;
    b.mass_kg = dynamic ? spec.mass_kg : 0.0;

    Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
    if (dynamic) {
      const CompositeMass mass = ComputeCompositeMass(parts, spec.mass_kg);
      b.X_NC = mass.X_NC;
      inertia = mass.principal_inertia;
      if (spec.inertia_kgm2) {  // given principal moments are in the node's axes
        b.X_NC.linear().setIdentity();
        inertia = *spec.inertia_kgm2;
      }
    }
    auto make = [&](const Shape& s) {
      return spec.type == BodySpec::Type::kStatic
                 ? MakeStaticShape(s, config_.collision_margin_m, *bullet_)
                 : MakeMovingShape(s, config_.collision_margin_m, *bullet_);
    };
    btCollisionShape* shape = nullptr;
    if (parts.size() == 1 && IsIdentity(b.X_NC.inverse() * parts[0].second)) {
      shape = make(*parts[0].first);  // the common case: no compound needed
    } else {
      auto compound = std::make_unique<btCompoundShape>();
      for (const auto& [s, X_NS] : parts) {
        compound->addChildShape(ToBullet(b.X_NC.inverse() * X_NS), make(*s));
      }
      shape = bullet_->Own(std::move(compound));
    }

    btRigidBody::btRigidBodyConstructionInfo info(b.mass_kg, nullptr, shape, ToBullet(inertia));
    info.m_startWorldTransform = ToBullet(X_WN * b.X_NC);
    info.m_friction = spec.friction;
    info.m_rollingFriction = spec.rolling_friction;
    info.m_spinningFriction = spec.spinning_friction;
    info.m_restitution = spec.restitution;
    info.m_linearDamping = spec.linear_damping;
    info.m_angularDamping = spec.angular_damping;
    b.body = std::make_unique<btRigidBody>(info);
    b.body->setUserIndex(i);
    // friction anchors keep a contact's friction point in place from step to step: without
    // them a held object creeps out of a friction grasp at about a millimetre per second
    b.body->setCollisionFlags(b.body->getCollisionFlags() |
                              btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    if (b.kinematic) {
      b.body->setCollisionFlags(b.body->getCollisionFlags() |
                                btCollisionObject::CF_KINEMATIC_OBJECT);
      b.body->setActivationState(DISABLE_DEACTIVATION);
    }
    if (dynamic && config_.ccd) SetContinuousCollision(b, parts);
    world.addRigidBody(b.body.get());
    bullet_->node_driver[i] = {b.body.get(), nullptr, -1, b.X_NC.inverse()};
    bullet_->body_of_node[i] = static_cast<int>(bullet_->bodies.size());
    bullet_->bodies.push_back(std::move(b));
  }
  X_WN_ = scene.initial_world_poses();
  X_WN_step_start_ = X_WN_;
  X_WN_last_step_start_ = X_WN_;
  SyncWorldPoses();
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::Step() {
  // velocities before the solver touches them, for the impacts' approach speeds
  auto& pre = bullet_->pre_step_velocity;
  pre.resize(bullet_->bodies.size());
  for (std::size_t k = 0; k < bullet_->bodies.size(); ++k) {
    const btRigidBody& body = *bullet_->bodies[k].body;
    pre[k] = {ToEigen(body.getLinearVelocity()), ToEigen(body.getAngularVelocity())};
  }
  X_WN_last_step_start_.swap(X_WN_step_start_);
  X_WN_step_start_ = X_WN_;
  // the solver's effort by what is in contact (the contacts of the step before)
  iterations_last_step_ = RobotTouchesADynamicBody()
                              ? config_.solver_iterations
                              : std::min(config_.free_solver_iterations, config_.solver_iterations);
  bullet_->world().getSolverInfo().m_numIterations = iterations_last_step_;
  auto& p_before = bullet_->pre_step_position;
  p_before.resize(bullet_->bodies.size());
  for (std::size_t k = 0; k < bullet_->bodies.size(); ++k) {
    p_before[k] = bullet_->bodies[k].body->getCenterOfMassPosition();
  }
  // one fixed step of exactly dt: maxSubSteps = 0 makes Bullet step by the given time
  bullet_->world().stepSimulation(dt(), 0);
  StopCompoundBodiesAtSurfacesPassed();
  time_s_ = static_cast<double>(++steps_) / config_.rate_hz;
  UpdateWorldPoses();
  DetectImpacts();
}

bool PhysicsWorld::RobotTouchesADynamicBody() const {
  btDispatcher* dispatcher = bullet_->world().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const auto robot = [](const btCollisionObject* o) {
      return o->getInternalType() == btCollisionObject::CO_FEATHERSTONE_LINK;
    };
    const auto dynamic = [](const btCollisionObject* o) {
      return o->getInternalType() == btCollisionObject::CO_RIGID_BODY &&
             !o->isStaticOrKinematicObject();
    };
    if ((robot(a) && dynamic(b)) || (robot(b) && dynamic(a))) return true;
  }
  return false;
}

void PhysicsWorld::StopCompoundBodiesAtSurfacesPassed() {
  for (std::size_t k = 0; k < bullet_->bodies.size(); ++k) {
    BulletBody& b = bullet_->bodies[k];
    btRigidBody& body = *b.body;
    if (b.ccd_radius_m <= 0 || !b.enabled || body.getCollisionShape()->isConvex()) continue;
    const btVector3 from = bullet_->pre_step_position[k];
    const btVector3 to = body.getCenterOfMassPosition();
    if ((to - from).length2() <= b.ccd_threshold_m * b.ccd_threshold_m) continue;
    const btSphereShape sphere(static_cast<btScalar>(b.ccd_radius_m));
    btTransform start = body.getWorldTransform(), end = start;
    start.setOrigin(from);
    ApproachedSurface hit(body, from, to);
    bullet_->world().convexSweepTest(&sphere, start, end, hit);
    if (!hit.hasHit()) continue;
    // where the sphere met the surface; the contact is resolved in the next step, as Bullet
    // does for the bodies it sweeps itself
    btTransform stopped = body.getWorldTransform();
    stopped.setOrigin(from.lerp(to, hit.m_closestHitFraction));
    body.setWorldTransform(stopped);
    body.setInterpolationWorldTransform(stopped);
    if (body.getMotionState()) body.getMotionState()->setWorldTransform(stopped);
  }
}

void PhysicsWorld::SyncWorldPoses() {
  const std::vector<Eigen::Isometry3d> before = X_WN_;
  UpdateWorldPoses();
  for (std::size_t i = 0; i < X_WN_.size(); ++i) {
    if (X_WN_[i].matrix() != before[i].matrix()) {
      X_WN_step_start_[i] = X_WN_[i];
      X_WN_last_step_start_[i] = X_WN_[i];
    }
  }
}

void PhysicsWorld::UpdateWorldPoses() {
  // parents come before children: one forward pass; nodes moved by Bullet take its pose
  const auto& drivers = bullet_->node_driver;
  for (std::size_t i = 0; i < X_WN_.size(); ++i) {
    const SceneNode& n = scene_.node(static_cast<int>(i));
    if (drivers[i].multibody) {
      X_WN_[i] = MultiBodyLinkPose(*drivers[i].multibody, drivers[i].link) * drivers[i].X_CN;
    } else if (drivers[i].object) {
      X_WN_[i] = ToEigen(drivers[i].object->getWorldTransform()) * drivers[i].X_CN;
    } else if (n.parent >= 0) {
      X_WN_[i] = X_WN_[n.parent] * n.X_PN;
    }
  }
}

void PhysicsWorld::DetectImpacts() {
  struct PairSum {
    double impulse = 0.0;
    double min_distance = 1e9;  // at the collision detection that opened the step [m]
    Eigen::Vector3d weighted_point = Eigen::Vector3d::Zero();
    Eigen::Vector3d weighted_normal = Eigen::Vector3d::Zero();
    const btCollisionObject* a = nullptr;  // ordered so that node(a) < node(b)
    const btCollisionObject* b = nullptr;
    bool flipped = false;
  };
  std::map<std::pair<int, int>, PairSum> step;
  btDispatcher* dispatcher = bullet_->world().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    const btCollisionObject* o0 = manifold->getBody0();
    const btCollisionObject* o1 = manifold->getBody1();
    const int n0 = o0->getUserIndex(), n1 = o1->getUserIndex();
    const bool flip = n1 < n0;
    PairSum& sum = step[{std::min(n0, n1), std::max(n0, n1)}];
    sum.a = flip ? o1 : o0;
    sum.b = flip ? o0 : o1;
    sum.flipped = flip;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& pt = manifold->getContactPoint(c);
      const double j = pt.getAppliedImpulse();
      if (j <= 0) continue;
      sum.impulse += j;
      sum.min_distance = std::min(sum.min_distance, static_cast<double>(pt.getDistance()));
      // normalWorldOnB points from body1 towards body0; our normal points from b towards a
      const Eigen::Vector3d n_B = ToEigen(pt.m_normalWorldOnB);
      sum.weighted_normal += j * (flip ? -n_B : n_B);
      sum.weighted_point +=
          j * 0.5 * (ToEigen(pt.getPositionWorldOnA()) + ToEigen(pt.getPositionWorldOnB()));
    }
  }

  auto mass_of = [this](int node) {
    const int k = node >= 0 ? bullet_->body_of_node[node] : -1;
    if (k >= 0) return bullet_->bodies[k].mass_kg;
    for (const TrackedObject& t : bullet_->tracked) {
      if (t.node == node) return t.mass_kg;
    }
    return 0.0;
  };
  auto velocity_at = [this](int node, const Eigen::Vector3d& p_W) -> Eigen::Vector3d {
    const int k = node >= 0 ? bullet_->body_of_node[node] : -1;
    if (k < 0 && node >= 0 && bullet_->node_driver[node].multibody) {
      // a robot link: the velocity over the step before this one of the point of the link at
      // p_W (a held object moves with the hand; only what closes on it strikes it)
      const Eigen::Vector3d p_before =
          X_WN_last_step_start_[node] * (X_WN_step_start_[node].inverse() * p_W);
      return (p_W - p_before) / dt();
    }
    if (k < 0) return Eigen::Vector3d::Zero();
    const auto& [v, w] = bullet_->pre_step_velocity[k];
    const Eigen::Vector3d p_WC = ToEigen(bullet_->bodies[k].body->getCenterOfMassPosition());
    return v + w.cross(p_W - p_WC);
  };

  auto& contacts = bullet_->contacts;
  // pairs that separated this step start afresh
  for (auto it = contacts.begin(); it != contacts.end();) {
    if (!step.count(it->first)) {
      it->second.last_impulse_Ns = 0.0;
      if (time_s_ - it->second.last_event_time_s > config_.impact_refractory_s) {
        it = contacts.erase(it);
        continue;
      }
    }
    ++it;
  }
  for (const auto& [key, sum] : step) {
    ContactPairState& state = contacts[key];
    const double previous = state.last_impulse_Ns;
    state.last_impulse_Ns = sum.impulse;
    if (sum.impulse < config_.impact_threshold_Ns) continue;
    const bool new_contact = previous <= 0.0;
    const bool sharp_rise = sum.impulse > config_.impact_rise_factor * previous;
    if (!new_contact && !sharp_rise) continue;
    if (time_s_ - state.last_event_time_s < config_.impact_refractory_s) continue;

    ImpactEvent e;
    e.p_W = sum.weighted_point / sum.impulse;
    e.n_W = sum.weighted_normal.normalized();
    e.impulse_Ns = sum.impulse;
    const int a = key.first, b = key.second;
    e.normal_speed_mps = std::max(0.0, -(velocity_at(a, e.p_W) - velocity_at(b, e.p_W)).dot(e.n_W));
    if (e.normal_speed_mps < config_.impact_min_speed_mps) continue;
    state.last_event_time_s = time_s_;
    // Bullet detects contacts at the start of a step, at a distance d (negative when the bodies
    // already overlap); the surfaces met when the approach speed had closed d. This places the
    // impact inside the step instead of at its end, so sound onsets are not late by a step.
    const double t_start = time_s_ - dt();
    e.time_s = time_s_;
    if (e.normal_speed_mps > 1e-6) {
      e.time_s =
          std::clamp(t_start + sum.min_distance / e.normal_speed_mps, t_start - dt(), time_s_);
    }
    auto describe = [this](int node, std::string& name, AcousticMaterial& material) {
      if (node < 0) return;
      const SceneNode& n = scene_.node(node);
      name = n.name;
      // attached shapes sound like the body that carries them
      const int owner = scene_.BodyOwner(node);
      material = n.acoustic != AcousticMaterial::kNone || owner < 0 ? n.acoustic
                                                                    : scene_.node(owner).acoustic;
    };
    describe(a, e.node_a, e.material_a);
    describe(b, e.node_b, e.material_b);
    e.mass_a_kg = mass_of(a);
    e.mass_b_kg = mass_of(b);
    impacts_.push_back(std::move(e));
  }
}

std::vector<ImpactEvent> PhysicsWorld::TakeImpacts() {
  std::vector<ImpactEvent> out;
  out.swap(impacts_);
  return out;
}

Eigen::Vector3d PhysicsWorld::LinearVelocity(int node) const {
  const int k = bullet_->body_of_node.at(node);
  if (k < 0) return Eigen::Vector3d::Zero();
  const btRigidBody& body = *bullet_->bodies[k].body;
  const Eigen::Vector3d p_WC = ToEigen(body.getCenterOfMassPosition());
  return ToEigen(body.getLinearVelocity()) +
         ToEigen(body.getAngularVelocity()).cross(X_WN_[node].translation() - p_WC);
}

Eigen::Vector3d PhysicsWorld::AngularVelocity(int node) const {
  const int k = bullet_->body_of_node.at(node);
  if (k < 0) return Eigen::Vector3d::Zero();
  return ToEigen(bullet_->bodies[k].body->getAngularVelocity());
}

void PhysicsWorld::SetBodyState(int node, const Eigen::Isometry3d& X_WN, const Eigen::Vector3d& v_W,
                                const Eigen::Vector3d& w_W) {
  const int k = bullet_->body_of_node.at(node);
  if (k < 0 || bullet_->bodies[k].kinematic || bullet_->bodies[k].mass_kg <= 0) {
    throw std::logic_error("SetBodyState needs a dynamic body: " + scene_.node(node).name);
  }
  BulletBody& b = bullet_->bodies[k];
  const Eigen::Isometry3d X_WC = X_WN * b.X_NC;
  b.body->setWorldTransform(ToBullet(X_WC));
  b.body->setInterpolationWorldTransform(ToBullet(X_WC));
  // v_W is the velocity of the node origin; the centre of mass moves with w x r on top
  const Eigen::Vector3d r = X_WC.translation() - X_WN.translation();
  b.body->setLinearVelocity(ToBullet(Eigen::Vector3d(v_W + w_W.cross(r))));
  b.body->setAngularVelocity(ToBullet(w_W));
  b.body->clearForces();
  b.body->activate(true);
  b.placed_at_step = steps_;
  SyncWorldPoses();
}

void PhysicsWorld::SetKinematicTarget(int node, const Eigen::Isometry3d& X_WN) {
  const int k = bullet_->body_of_node.at(node);
  if (k < 0 || !bullet_->bodies[k].kinematic) {
    throw std::logic_error("SetKinematicTarget needs a kinematic body: " + scene_.node(node).name);
  }
  // Bullet derives the velocity contacts see from the previous and this transform
  bullet_->bodies[k].body->setWorldTransform(ToBullet(X_WN * bullet_->bodies[k].X_NC));
}

void PhysicsWorld::SetBodyEnabled(int node, bool enabled) {
  const int k = bullet_->body_of_node.at(node);
  if (k < 0) throw std::logic_error("SetBodyEnabled needs a body: " + scene_.node(node).name);
  BulletBody& b = bullet_->bodies[k];
  if (b.enabled == enabled) return;
  if (enabled) {
    bullet_->world().addRigidBody(b.body.get());
    b.body->activate(true);
    b.placed_at_step = steps_;
  } else {
    bullet_->world().removeRigidBody(b.body.get());
  }
  b.enabled = enabled;
}

bool PhysicsWorld::IsBodyEnabled(int node) const {
  const int k = bullet_->body_of_node.at(node);
  return k >= 0 && bullet_->bodies[k].enabled;
}

bool PhysicsWorld::IsBodySleeping(int node) const {
  const int k = bullet_->body_of_node.at(node);
  return k >= 0 && bullet_->bodies[k].body->getActivationState() == ISLAND_SLEEPING;
}

}  // namespace kitchensim::sim
