#pragma once

// Bullet collision shapes for scene shapes. sim/ internal: used by the physics world and robots.

#include <Eigen/Geometry>

#include "sim/physics/bullet_world.h"
#include "sim/scene/shape.h"

namespace kitchensim::sim {

/// A shape that a moving body can carry: primitives as themselves, meshes as their convex
/// hull, or as a compound of convex hulls when the shape has convex parts. Owned by `world`.
btCollisionShape* MakeMovingShape(const Shape& shape, double margin_m, BulletWorld& world);

/// A shape for static geometry: primitives as themselves, meshes as BVH triangle meshes.
btCollisionShape* MakeStaticShape(const Shape& shape, double margin_m, BulletWorld& world);

/// Mass properties of a set of shapes rigidly attached to one body, in the body node's frame N:
/// the mass split by volume (uniform density).
struct CompositeMass {
  Eigen::Isometry3d X_NC = Eigen::Isometry3d::Identity();  ///< centre of mass, principal axes
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();
};
CompositeMass ComputeCompositeMass(
    const std::vector<std::pair<const Shape*, Eigen::Isometry3d>>& parts, double mass_kg);

}  // namespace kitchensim::sim
