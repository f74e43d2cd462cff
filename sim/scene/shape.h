#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/scene/triangle_mesh.h"

namespace kitchensim::sim {

/// The geometry of a scene node, in the node's frame. Cylinders and capsules lie along z.
struct Shape {
  enum class Kind { kBox, kSphere, kCylinder, kCapsule, kMesh };

  Kind kind = Kind::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: full extents [m]
  double radius = 0.0;                             ///< sphere, cylinder, capsule [m]
  double length = 0.0;  ///< cylinder: full height; capsule: length of the straight part [m]
  /// Mesh shapes: the triangles (already scaled and converted to z-up metres), shared read-only.
  std::shared_ptr<const TriangleMesh> mesh;
  /// Mesh shapes: convex pieces from a decomposition file, used as the collision shape of a
  /// dynamic body instead of the convex hull. Empty when none was given.
  std::vector<std::shared_ptr<const TriangleMesh>> convex_parts;
  std::string mesh_file;  ///< for reporting; empty for primitives

  /// Volume [m^3] (meshes: of the closed triangle surface).
  double Volume() const;
  /// Extent along the node's z axis [m]: how tall the shape stands when the node is upright
  /// (meshes: the span of their vertices' z).
  double Height() const;
  /// Centre of volume in the node frame [m].
  Eigen::Vector3d Centroid() const;
  /// Rotational inertia about the centroid, axes of the node frame, for a uniform density and
  /// mass `mass_kg` [kg m^2].
  Eigen::Matrix3d InertiaAboutCentroid(double mass_kg) const;
  /// A triangle tessellation for rendering and export.
  TriangleMesh Tessellate() const;
  /// Short description for listings, e.g. "box 0.60x0.40x0.90".
  std::string Describe() const;
};

/// Volume, centroid and inertia (about the centroid) of a closed triangle mesh with uniform
/// density, by the divergence theorem over signed tetrahedra.
struct MeshMassProperties {
  double volume = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_per_kg = Eigen::Matrix3d::Zero();  ///< about the centroid, per kg
};
MeshMassProperties ComputeMeshMassProperties(const TriangleMesh& mesh);

}  // namespace kitchensim::sim
