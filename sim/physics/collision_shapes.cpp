#include "sim/physics/collision_shapes.h"

#include <BulletCollision/CollisionShapes/btShapeHull.h>

#include <Eigen/Eigenvalues>

#include "sim/physics/bullet_conversions.h"

namespace kitchensim::sim {
namespace {

btCollisionShape* ConvexHull(const TriangleMesh& mesh, double margin_m, BulletWorld& world) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const auto& v : mesh.vertices) hull->addPoint(ToBullet(v), false);
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();  // drops interior points: the hull is all Bullet needs
  hull->setMargin(margin_m);
  return world.Own(std::move(hull));
}

btCollisionShape* Primitive(const Shape& shape, double margin_m, BulletWorld& world) {
  std::unique_ptr<btCollisionShape> s;
  switch (shape.kind) {
    case Shape::Kind::kBox:
      s = std::make_unique<btBoxShape>(ToBullet(Eigen::Vector3d(0.5 * shape.size)));
      break;
    case Shape::Kind::kSphere:
      s = std::make_unique<btSphereShape>(shape.radius);
      break;
    case Shape::Kind::kCylinder:
      s = std::make_unique<btCylinderShapeZ>(
          btVector3(shape.radius, shape.radius, 0.5 * shape.length));
      break;
    case Shape::Kind::kCapsule:
      s = std::make_unique<btCapsuleShapeZ>(shape.radius, shape.length);
      break;
    case Shape::Kind::kMesh:
      return nullptr;
  }
  // boxes and cylinders keep their size with the margin inside; spheres and capsules are all
  // margin, so theirs stays
  if (shape.kind == Shape::Kind::kBox || shape.kind == Shape::Kind::kCylinder) {
    const double smallest = shape.kind == Shape::Kind::kBox ? shape.size.minCoeff()
                                                            : std::min(shape.radius, shape.length);
    s->setMargin(std::min(margin_m, 0.1 * smallest));
  }
  return world.Own(std::move(s));
}

}  // namespace

btCollisionShape* MakeMovingShape(const Shape& shape, double margin_m, BulletWorld& world) {
  if (shape.kind != Shape::Kind::kMesh) return Primitive(shape, margin_m, world);
  if (shape.convex_parts.empty()) return ConvexHull(*shape.mesh, margin_m, world);
  auto compound = std::make_unique<btCompoundShape>();
  for (const auto& part : shape.convex_parts) {
    btTransform identity;
    identity.setIdentity();
    compound->addChildShape(identity, ConvexHull(*part, margin_m, world));
  }
  return world.Own(std::move(compound));
}

btCollisionShape* MakeStaticShape(const Shape& shape, double margin_m, BulletWorld& world) {
  if (shape.kind != Shape::Kind::kMesh) return Primitive(shape, margin_m, world);
  const TriangleMesh& mesh = *shape.mesh;
  std::vector<double>& vertices = world.NewVertexBuffer();
  std::vector<int>& indices = world.NewIndexBuffer();
  for (const auto& v : mesh.vertices) vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
  for (const auto& t : mesh.triangles) indices.insert(indices.end(), {t[0], t[1], t[2]});
  auto array = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(mesh.triangles.size()), indices.data(), 3 * sizeof(int),
      static_cast<int>(mesh.vertices.size()), vertices.data(), 3 * sizeof(double));
  auto bvh = std::make_unique<btBvhTriangleMeshShape>(world.Own(std::move(array)), true);
  bvh->setMargin(margin_m);
  return world.Own(std::move(bvh));
}

CompositeMass ComputeCompositeMass(
    const std::vector<std::pair<const Shape*, Eigen::Isometry3d>>& parts, double mass_kg) {
  double volume = 0.0;
  for (const auto& [shape, X_NS] : parts) volume += shape->Volume();
  CompositeMass out;
  if (volume <= 0.0) return out;
  // centre of mass
  Eigen::Vector3d p_NC = Eigen::Vector3d::Zero();
  for (const auto& [shape, X_NS] : parts) {
    p_NC += shape->Volume() / volume * (X_NS * shape->Centroid());
  }
  // inertia about the centre of mass, by the parallel axis theorem
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const auto& [shape, X_NS] : parts) {
    const double m = mass_kg * shape->Volume() / volume;
    const Eigen::Matrix3d R = X_NS.linear();
    const Eigen::Vector3d d = X_NS * shape->Centroid() - p_NC;
    I += R * shape->InertiaAboutCentroid(m) * R.transpose() +
         m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  // keep the node's own axes when the inertia is already diagonal in them (the usual case):
  // the eigen decomposition would otherwise permute axes for no reason
  const Eigen::Matrix3d off = I - Eigen::Matrix3d(I.diagonal().asDiagonal());
  if (off.norm() <= 1e-12 * I.norm()) {
    axes.setIdentity();
    out.principal_inertia = I.diagonal();
  } else {
    out.principal_inertia = eig.eigenvalues();
  }
  out.X_NC.linear() = axes;
  out.X_NC.translation() = p_NC;
  return out;
}

}  // namespace kitchensim::sim
