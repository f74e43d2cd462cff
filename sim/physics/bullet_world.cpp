#include "sim/physics/bullet_world.h"

#include "sim/physics/bullet_conversions.h"

namespace kitchensim::sim {

BulletWorld::BulletWorld()
    : configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btMultiBodyConstraintSolver>()),
      world_(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                        solver_.get(), configuration_.get())) {}

BulletWorld::~BulletWorld() {
  // Bodies must leave the world before the world goes, and the world before its shapes.
  for (auto& b : bodies) {
    if (b.body && b.enabled) world_->removeRigidBody(b.body.get());
  }
  for (auto& o : static_objects) world_->removeCollisionObject(o.get());
  for (int i = world_->getNumMultibodies() - 1; i >= 0; --i) {
    world_->removeMultiBody(world_->getMultiBody(i));
  }
  for (int i = world_->getNumCollisionObjects() - 1; i >= 0; --i) {
    world_->removeCollisionObject(world_->getCollisionObjectArray()[i]);
  }
  world_.reset();
}

btCollisionShape* BulletWorld::Own(std::unique_ptr<btCollisionShape> shape) {
  shapes_.push_back(std::move(shape));
  return shapes_.back().get();
}

btTriangleIndexVertexArray* BulletWorld::Own(std::unique_ptr<btTriangleIndexVertexArray> mesh) {
  meshes_.push_back(std::move(mesh));
  return meshes_.back().get();
}

std::vector<double>& BulletWorld::NewVertexBuffer() {
  vertex_buffers_.push_back(std::make_unique<std::vector<double>>());
  return *vertex_buffers_.back();
}

std::vector<int>& BulletWorld::NewIndexBuffer() {
  index_buffers_.push_back(std::make_unique<std::vector<int>>());
  return *index_buffers_.back();
}

Eigen::Isometry3d MultiBodyLinkPose(const btMultiBody& multibody, int link) {
  if (link < 0) return ToEigen(multibody.getBaseWorldTransform());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = ToEigen(multibody.localPosToWorld(link, btVector3(0, 0, 0)));
  X.linear() = ToEigen(multibody.localFrameToWorld(link, btMatrix3x3::getIdentity()));
  return X;
}

}  // namespace kitchensim::sim
