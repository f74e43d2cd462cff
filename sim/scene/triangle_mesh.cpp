#include "sim/scene/triangle_mesh.h"

#include <cmath>

namespace kitchensim::sim {

Eigen::Vector3d TriangleMesh::Min() const {
  if (vertices.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = vertices.front();
  for (const auto& v : vertices) lo = lo.cwiseMin(v);
  return lo;
}

Eigen::Vector3d TriangleMesh::Max() const {
  if (vertices.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = vertices.front();
  for (const auto& v : vertices) hi = hi.cwiseMax(v);
  return hi;
}

void TriangleMesh::Append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size) {
  TriangleMesh mesh;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  }
  // two triangles per face, wound counter-clockwise seen from outside
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.emplace_back(f[0], f[1], f[2]);
    mesh.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return mesh;
}

namespace {

// A surface of revolution about z through the rings (radius, z), closed by poles at the first
// and last ring when their radius is zero, or by flat caps otherwise.
TriangleMesh Revolve(const std::vector<Eigen::Vector2d>& rings, int segments) {
  TriangleMesh mesh;
  const int n_rings = static_cast<int>(rings.size());
  for (const auto& ring : rings) {
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * M_PI * s / segments;
      mesh.vertices.emplace_back(ring.x() * std::cos(phi), ring.x() * std::sin(phi), ring.y());
    }
  }
  auto idx = [segments](int r, int s) { return r * segments + (s % segments); };
  for (int r = 0; r + 1 < n_rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      mesh.triangles.emplace_back(idx(r, s), idx(r, s + 1), idx(r + 1, s + 1));
      mesh.triangles.emplace_back(idx(r, s), idx(r + 1, s + 1), idx(r + 1, s));
    }
  }
  // caps: a centre vertex at each end
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, rings.front().y());
  const int top = bottom + 1;
  mesh.vertices.emplace_back(0, 0, rings.back().y());
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.emplace_back(bottom, idx(0, s + 1), idx(0, s));
    mesh.triangles.emplace_back(top, idx(n_rings - 1, s), idx(n_rings - 1, s + 1));
  }
  return mesh;
}

}  // namespace

TriangleMesh MakeCylinderMesh(double radius, double length, int segments) {
  return Revolve({{radius, -0.5 * length}, {radius, 0.5 * length}}, segments);
}

TriangleMesh MakeSphereMesh(double radius, int segments) {
  std::vector<Eigen::Vector2d> rings;
  const int n = segments / 2;
  for (int i = 1; i < n; ++i) {
    const double theta = M_PI * i / n;  // from the south pole up
    rings.emplace_back(radius * std::sin(theta), -radius * std::cos(theta));
  }
  return Revolve(rings, segments);
}

TriangleMesh MakeCapsuleMesh(double radius, double length, int segments) {
  std::vector<Eigen::Vector2d> rings;
  const int n = segments / 4;
  for (int i = 1; i <= n; ++i) {  // bottom hemisphere
    const double theta = 0.5 * M_PI * i / n;
    rings.emplace_back(radius * std::sin(theta), -0.5 * length - radius * std::cos(theta));
  }
  for (int i = 0; i < n; ++i) {  // top hemisphere
    const double theta = 0.5 * M_PI * (n - i) / n;
    rings.emplace_back(radius * std::sin(theta), 0.5 * length + radius * std::cos(theta));
  }
  return Revolve(rings, segments);
}

}  // namespace kitchensim::sim
