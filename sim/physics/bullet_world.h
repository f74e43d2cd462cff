#pragma once

// The Bullet objects behind a PhysicsWorld. Include only from sim/ .cpp files: Bullet types do
// not leave sim/.

#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace kitchensim::sim {

/// One rigid body made from a scene node (and its attached descendants).
struct BulletBody {
  int node = -1;
  std::unique_ptr<btRigidBody> body;
  /// The body frame used by Bullet is the centre of mass with principal axes: X_NC.
  Eigen::Isometry3d X_NC = Eigen::Isometry3d::Identity();
  bool enabled = true;
  bool kinematic = false;
  double mass_kg = 0.0;
  int collision_group = 0;
  int collision_mask = 0;
  /// The step count when the body was last placed or enabled from outside (a drop, a spawn):
  /// the physics monitor does not count the energy it was given then.
  long placed_at_step = -1;
  /// Continuous collision detection (PhysicsWorld): above this motion in one step [m] a sphere
  /// of ccd_radius_m is swept along it; 0: none.
  double ccd_threshold_m = 0.0;
  double ccd_radius_m = 0.0;
};

/// A collision object made outside the physics world (a robot link) whose pose a scene node
/// follows: X_WN = X_W(object) * X_NC^-1.
struct TrackedObject {
  int node = -1;
  const btCollisionObject* object = nullptr;
  Eigen::Isometry3d X_NC = Eigen::Isometry3d::Identity();
  double mass_kg = 0.0;
};

/// The Bullet object whose pose a scene node follows: X_WN = X_W(object) * X_CN, where the
/// object is a collision object, or a multibody link (link -1: the base).
struct NodeDriver {
  const btCollisionObject* object = nullptr;
  const btMultiBody* multibody = nullptr;
  int link = -1;
  Eigen::Isometry3d X_CN = Eigen::Isometry3d::Identity();
};

/// The world pose of a multibody link's frame (its centre of mass, principal axes); link -1 is
/// the base.
Eigen::Isometry3d MultiBodyLinkPose(const btMultiBody& multibody, int link);

/// Per-pair contact bookkeeping for impact detection.
struct ContactPairState {
  double last_impulse_Ns = 0.0;
  double last_event_time_s = -1e9;
};

class BulletWorld {
 public:
  BulletWorld();
  ~BulletWorld();

  btMultiBodyDynamicsWorld& world() { return *world_; }
  const btMultiBodyDynamicsWorld& world() const { return *world_; }

  /// Keeps a collision shape (and anything it points into) alive as long as the world.
  btCollisionShape* Own(std::unique_ptr<btCollisionShape> shape);
  btTriangleIndexVertexArray* Own(std::unique_ptr<btTriangleIndexVertexArray> mesh);
  /// Storage for triangle data that a btTriangleIndexVertexArray points into.
  std::vector<double>& NewVertexBuffer();
  std::vector<int>& NewIndexBuffer();

  std::vector<BulletBody> bodies;  ///< one per body node, in node order
  std::vector<int> body_of_node;   ///< node index -> index into bodies, -1 for none
  std::vector<std::unique_ptr<btCollisionObject>> static_objects;
  std::vector<TrackedObject> tracked;   ///< filled by sim/robot
  std::vector<NodeDriver> node_driver;  ///< one per scene node; null object: follows its parent
  std::map<std::pair<int, int>, ContactPairState> contacts;  ///< keyed by (node a, node b)
  /// Velocities of bodies at the start of the step, for relative normal speeds of impacts.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pre_step_velocity;
  /// Centres of mass of bodies at the start of the step, for continuous collision detection.
  std::vector<btVector3> pre_step_position;

 private:
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> meshes_;
  std::vector<std::unique_ptr<std::vector<double>>> vertex_buffers_;
  std::vector<std::unique_ptr<std::vector<int>>> index_buffers_;
};

}  // namespace kitchensim::sim
