#pragma once

#include <Eigen/Core>
#include <vector>

namespace kitchensim::sim {

/// An indexed triangle mesh in its own frame [m]. Counter-clockwise triangles seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
  /// Axis-aligned bounds; both zero for an empty mesh.
  Eigen::Vector3d Min() const;
  Eigen::Vector3d Max() const;
  /// Appends `other`, re-indexing its triangles.
  void Append(const TriangleMesh& other);
};

/// Tessellations of the primitive shapes, centred on the origin; cylinders and capsules along z.
/// `segments` is the number of facets around the axis.
TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size);
TriangleMesh MakeSphereMesh(double radius, int segments = 24);
TriangleMesh MakeCylinderMesh(double radius, double length, int segments = 32);
TriangleMesh MakeCapsuleMesh(double radius, double length, int segments = 24);

}  // namespace kitchensim::sim
