#include "sim/scene/shape.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kitchensim::sim {

MeshMassProperties ComputeMeshMassProperties(const TriangleMesh& mesh) {
  // Each triangle with the origin spans a signed tetrahedron; summing their volume, first and
  // second moments gives the solid's (exact for a closed, consistently wound surface).
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T dV
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first += v * (a + b + c) / 4.0;
    // covariance of a tetrahedron with one vertex at the origin: v/20 (sum x x^T + s s^T)
    const Eigen::Vector3d s = a + b + c;
    second +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MeshMassProperties out;
  if (std::abs(volume) < 1e-15) return out;
  if (volume < 0) {  // inward-wound mesh: flip every sign
    volume = -volume;
    first = -first;
    second = -second;
  }
  out.volume = volume;
  out.centroid = first / volume;
  const Eigen::Matrix3d cov = second / volume - out.centroid * out.centroid.transpose();
  out.inertia_per_kg = cov.trace() * Eigen::Matrix3d::Identity() - cov;
  return out;
}

double Shape::Volume() const {
  switch (kind) {
    case Kind::kBox:
      return size.prod();
    case Kind::kSphere:
      return 4.0 / 3.0 * M_PI * std::pow(radius, 3);
    case Kind::kCylinder:
      return M_PI * radius * radius * length;
    case Kind::kCapsule:
      return M_PI * radius * radius * length + 4.0 / 3.0 * M_PI * std::pow(radius, 3);
    case Kind::kMesh:
      return mesh ? ComputeMeshMassProperties(*mesh).volume : 0.0;
  }
  return 0.0;
}

double Shape::Height() const {
  switch (kind) {
    case Kind::kBox:
      return size.z();
    case Kind::kSphere:
      return 2.0 * radius;
    case Kind::kCylinder:
      return length;
    case Kind::kCapsule:
      return length + 2.0 * radius;
    case Kind::kMesh: {
      if (!mesh || mesh->vertices.empty()) return 0.0;
      double lo = mesh->vertices.front().z();
      double hi = lo;
      for (const Eigen::Vector3d& v : mesh->vertices) {
        lo = std::min(lo, v.z());
        hi = std::max(hi, v.z());
      }
      return hi - lo;
    }
  }
  return 0.0;
}

Eigen::Vector3d Shape::Centroid() const {
  if (kind == Kind::kMesh && mesh) return ComputeMeshMassProperties(*mesh).centroid;
  return Eigen::Vector3d::Zero();
}

Eigen::Matrix3d Shape::InertiaAboutCentroid(double m) const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  switch (kind) {
    case Kind::kBox: {
      const Eigen::Vector3d s2 = size.cwiseProduct(size);
      d = m / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
      break;
    }
    case Kind::kSphere:
      d.setConstant(0.4 * m * radius * radius);
      break;
    case Kind::kCylinder: {
      const double ixx = m / 12.0 * (3 * radius * radius + length * length);
      d = Eigen::Vector3d(ixx, ixx, 0.5 * m * radius * radius);
      break;
    }
    case Kind::kCapsule: {
      // a cylinder plus two hemispheres, masses split by volume
      const double r = radius, l = length;
      const double v_cyl = M_PI * r * r * l, v_sph = 4.0 / 3.0 * M_PI * r * r * r;
      const double m_cyl = m * v_cyl / (v_cyl + v_sph), m_sph = m - m_cyl;
      const double izz = 0.5 * m_cyl * r * r + 0.4 * m_sph * r * r;
      // hemisphere centroids sit 3r/8 beyond the cylinder ends
      const double ixx = m_cyl * (3 * r * r + l * l) / 12.0 +
                         m_sph * (0.4 * r * r + l * l / 4.0 + 3.0 * l * r / 8.0);
      d = Eigen::Vector3d(ixx, ixx, izz);
      break;
    }
    case Kind::kMesh:
      if (mesh) return m * ComputeMeshMassProperties(*mesh).inertia_per_kg;
      break;
  }
  return d.asDiagonal();
}

TriangleMesh Shape::Tessellate() const {
  switch (kind) {
    case Kind::kBox:
      return MakeBoxMesh(size);
    case Kind::kSphere:
      return MakeSphereMesh(radius);
    case Kind::kCylinder:
      return MakeCylinderMesh(radius, length);
    case Kind::kCapsule:
      return MakeCapsuleMesh(radius, length);
    case Kind::kMesh:
      return mesh ? *mesh : TriangleMesh{};
  }
  return {};
}

std::string Shape::Describe() const {
  char buf[160];
  switch (kind) {
    case Kind::kBox:
      std::snprintf(buf, sizeof(buf), "box %.3gx%.3gx%.3g", size.x(), size.y(), size.z());
      break;
    case Kind::kSphere:
      std::snprintf(buf, sizeof(buf), "sphere r=%.3g", radius);
      break;
    case Kind::kCylinder:
      std::snprintf(buf, sizeof(buf), "cylinder r=%.3g l=%.3g", radius, length);
      break;
    case Kind::kCapsule:
      std::snprintf(buf, sizeof(buf), "capsule r=%.3g l=%.3g", radius, length);
      break;
    case Kind::kMesh:
      std::snprintf(buf, sizeof(buf), "mesh %s (%zu triangles)", mesh_file.c_str(),
                    mesh ? mesh->triangles.size() : std::size_t{0});
      break;
  }
  return buf;
}

}  // namespace kitchensim::sim
