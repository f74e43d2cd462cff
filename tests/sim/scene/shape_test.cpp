#include "sim/scene/shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace kitchensim::sim {
namespace {

// The tessellation integrated by the divergence theorem must agree with the closed forms: a
// check of both. Box tessellation is exact; round shapes lose volume as 1 - sin(2pi/n)/(2pi/n).
TEST(ShapeTest, ClosedFormMassPropertiesMatchTheMeshIntegral) {
  Shape box;
  box.kind = Shape::Kind::kBox;
  box.size = Eigen::Vector3d(0.3, 0.2, 0.1);
  const auto p = ComputeMeshMassProperties(box.Tessellate());
  EXPECT_NEAR(p.volume, box.Volume(), 1e-12);
  EXPECT_TRUE((2.0 * p.inertia_per_kg).isApprox(box.InertiaAboutCentroid(2.0), 1e-9));

  Shape cyl;
  cyl.kind = Shape::Kind::kCylinder;
  cyl.radius = 0.04;
  cyl.length = 0.12;
  TriangleMesh fine = MakeCylinderMesh(cyl.radius, cyl.length, 256);
  const auto q = ComputeMeshMassProperties(fine);
  EXPECT_NEAR(q.volume, cyl.Volume(), 1e-3 * cyl.Volume());
  EXPECT_TRUE(q.centroid.norm() < 1e-9);
  EXPECT_TRUE(q.inertia_per_kg.isApprox(cyl.InertiaAboutCentroid(1.0), 2e-3));

  Shape sphere;
  sphere.kind = Shape::Kind::kSphere;
  sphere.radius = 0.05;
  const auto r = ComputeMeshMassProperties(MakeSphereMesh(sphere.radius, 128));
  EXPECT_NEAR(r.volume, sphere.Volume(), 3e-3 * sphere.Volume());
}

TEST(ShapeTest, CapsuleInertiaMatchesItsMesh) {
  Shape cap;
  cap.kind = Shape::Kind::kCapsule;
  cap.radius = 0.03;
  cap.length = 0.1;
  const auto p = ComputeMeshMassProperties(MakeCapsuleMesh(cap.radius, cap.length, 128));
  EXPECT_NEAR(p.volume, cap.Volume(), 5e-3 * cap.Volume());
  EXPECT_TRUE(p.inertia_per_kg.isApprox(cap.InertiaAboutCentroid(1.0), 1e-2));
}

// How tall a shape stands along its node's z: the grasp height of a task's object comes from it
// (cli/task_config.cpp). A mesh's height is its vertices' span, here a closed cylinder's.
TEST(ShapeTest, HeightIsTheExtentAlongZ) {
  Shape box;
  box.kind = Shape::Kind::kBox;
  box.size = Eigen::Vector3d(0.3, 0.2, 0.1);
  EXPECT_DOUBLE_EQ(box.Height(), 0.1);
  Shape cyl;
  cyl.kind = Shape::Kind::kCylinder;
  cyl.radius = 0.033;
  cyl.length = 0.122;
  EXPECT_DOUBLE_EQ(cyl.Height(), 0.122);
  Shape cap;
  cap.kind = Shape::Kind::kCapsule;
  cap.radius = 0.02;
  cap.length = 0.1;
  EXPECT_DOUBLE_EQ(cap.Height(), 0.14);
  Shape sphere;
  sphere.kind = Shape::Kind::kSphere;
  sphere.radius = 0.05;
  EXPECT_DOUBLE_EQ(sphere.Height(), 0.1);
  Shape mesh;
  mesh.kind = Shape::Kind::kMesh;
  mesh.mesh = std::make_shared<const TriangleMesh>(MakeCylinderMesh(0.04, 0.095, 32));
  EXPECT_NEAR(mesh.Height(), 0.095, 1e-12);
  mesh.mesh = std::make_shared<const TriangleMesh>();
  EXPECT_EQ(mesh.Height(), 0.0);
}

}  // namespace
}  // namespace kitchensim::sim
