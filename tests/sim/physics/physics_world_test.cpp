#include "sim/physics/physics_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/scene/scene_loader.h"

namespace kitchensim::sim {
namespace {

constexpr double kG = 9.81;

Scene LoadInline(const std::string& yaml) {
  MeshCache meshes;
  return LoadSceneFromString(yaml, "inline.yaml", meshes);
}

// A 10 cm box whose lowest face starts `height` above a static floor.
std::string DropScene(double height, double restitution) {
  return R"(
nodes:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shape: {box: [4, 4, 0.1]}
    body: {type: static, restitution: 1.0, friction: 0.8}
    acoustic: wood
  - name: box
    pose: {xyz: [0, 0, )" +
         std::to_string(height + 0.05) + R"(]}
    shape: {box: [0.1, 0.1, 0.1]}
    body: {type: dynamic, mass: 0.5, restitution: )" +
         std::to_string(restitution) + R"(}
    acoustic: cardboard
)";
}

TEST(PhysicsWorldTest, DroppedBoxFirstImpactWithinOneStepOfFreeFallTime) {
  for (const double h : {0.1, 0.5, 1.0}) {
    const Scene scene = LoadInline(DropScene(h, 0.3));
    PhysicsWorld world(scene, PhysicsConfig{});
    std::vector<ImpactEvent> impacts;
    while (world.time() < 2.0 && impacts.empty()) {
      world.Step();
      impacts = world.TakeImpacts();
    }
    ASSERT_FALSE(impacts.empty()) << "h = " << h;
    const double expected = std::sqrt(2 * h / kG);
    EXPECT_NEAR(impacts.front().time_s, expected, world.dt()) << "h = " << h;
    EXPECT_EQ(impacts.front().node_a, "floor");
    EXPECT_EQ(impacts.front().node_b, "box");
    EXPECT_EQ(impacts.front().material_b, AcousticMaterial::kCardboard);
    EXPECT_NEAR(impacts.front().p_W.z(), 0.0, 0.01);
    // approach speed before the step: sqrt(2 g h) less at most one step of gravity
    EXPECT_NEAR(impacts.front().normal_speed_mps, std::sqrt(2 * kG * h), kG * world.dt() + 0.05);
  }
}

TEST(PhysicsWorldTest, ImpactImpulseMatchesMomentumChange) {
  // A perfectly inelastic-to-elastic range: the floor has e = 1, so the pair's e is the box's.
  for (const double e : {0.0, 0.3, 0.6}) {
    const double h = 0.3, m = 0.5;
    const Scene scene = LoadInline(DropScene(h, e));
    PhysicsWorld world(scene, PhysicsConfig{});
    double impulse = 0.0, v_before = 0.0;
    bool hit = false;
    while (world.time() < 1.0) {
      const double vz = world.LinearVelocity(*scene.Find("box")).z();
      world.Step();
      for (const auto& impact : world.TakeImpacts()) {
        if (!hit) {
          hit = true;
          v_before = -vz;
          impulse = impact.impulse_Ns;
        }
      }
      if (hit) break;
    }
    ASSERT_TRUE(hit);
    const double expected = m * v_before * (1 + e);
    EXPECT_NEAR(impulse, expected, 0.2 * expected) << "e = " << e;
  }
}

TEST(PhysicsWorldTest, PropRestingOnCounterMovesLessThanAMillimetreIn10s) {
  const Scene scene = LoadInline(R"(
nodes:
  - name: counter
    pose: {xyz: [0, 0, 0.45]}
    shape: {box: [1.2, 0.6, 0.9]}
    body: {type: static, friction: 0.7}
  - name: cup
    pose: {xyz: [0.1, 0.05, 0.95]}
    shape: {cylinder: {radius: 0.04, length: 0.1}}
    body: {type: dynamic, mass: 0.3, friction: 0.7}
)");
  PhysicsWorld world(scene, PhysicsConfig{});
  const int cup = *scene.Find("cup");
  // let the contact settle for a quarter second, then watch for 10 s
  while (world.time() < 0.25) world.Step();
  const Eigen::Vector3d start = world.world_pose(cup).translation();
  while (world.time() < 10.25) world.Step();
  EXPECT_LT((world.world_pose(cup).translation() - start).norm(), 1e-3);
  EXPECT_NEAR(world.world_pose(cup).translation().z(), 0.95, 2e-3);
}

TEST(PhysicsWorldTest, RestingBodySleepsWithFewIterationsAndWakesWhenMoved) {
  const Scene scene = LoadInline(DropScene(0.2, 0.3));
  PhysicsWorld world(scene, PhysicsConfig{});
  const int box = *scene.Find("box");
  // no robot touches it: the solver takes the free step's iterations
  world.Step();
  EXPECT_EQ(world.solver_iterations_last_step(), PhysicsConfig{}.free_solver_iterations);
  while (world.time() < 1.0) world.Step();
  EXPECT_FALSE(world.IsBodySleeping(box));  // landed, but not yet at rest for 2 s
  while (world.time() < 4.0) world.Step();
  ASSERT_TRUE(world.IsBodySleeping(box));
  const Eigen::Isometry3d X_rest = world.world_pose(box);
  for (int i = 0; i < 240; ++i) world.Step();
  EXPECT_EQ(world.world_pose(box).matrix(), X_rest.matrix());  // asleep: not integrated at all
  EXPECT_NEAR(X_rest.translation().z(), 0.05, 0.005);          // resting on the floor
  // a throw wakes it
  world.SetBodyState(box, X_rest, Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero());
  world.Step();
  EXPECT_FALSE(world.IsBodySleeping(box));
  EXPECT_GT(world.world_pose(box).translation().z(), X_rest.translation().z());
}

TEST(PhysicsWorldTest, AttachedChildrenFollowTheirBody) {
  const Scene scene = LoadInline(R"(
nodes:
  - name: floor
    shape: {box: [4, 4, 0.1]}
    pose: {xyz: [0, 0, -0.05]}
  - name: mug
    pose: {xyz: [0, 0, 0.5]}
    shape: {cylinder: {radius: 0.04, length: 0.1}}
    body: {type: dynamic, mass: 0.3}
    children:
      - name: handle
        pose: {xyz: [0.05, 0, 0]}
        shape: {box: [0.02, 0.01, 0.06]}
      - name: marker
        pose: {xyz: [0, 0, 0.05]}
)");
  PhysicsWorld world(scene, PhysicsConfig{});
  for (int i = 0; i < 240; ++i) world.Step();
  const auto& X_WMug = world.world_pose(*scene.Find("mug"));
  const auto& X_WHandle = world.world_pose(*scene.Find("handle"));
  EXPECT_LT(X_WMug.translation().z(), 0.1) << "the mug must have fallen";
  const Eigen::Isometry3d X_MugHandle = X_WMug.inverse() * X_WHandle;
  EXPECT_TRUE(X_MugHandle.translation().isApprox(Eigen::Vector3d(0.05, 0, 0), 1e-9));
}

TEST(PhysicsWorldTest, KinematicBodyFollowsTargetsAndPushesProps) {
  const Scene scene = LoadInline(R"(
nodes:
  - name: floor
    shape: {box: [4, 4, 0.1]}
    pose: {xyz: [0, 0, -0.05]}
  - name: pusher
    pose: {xyz: [-0.3, 0, 0.1]}
    shape: {box: [0.05, 0.3, 0.2]}
    body: {type: kinematic}
  - name: can
    pose: {xyz: [0, 0, 0.06]}
    shape: {cylinder: {radius: 0.033, length: 0.12}}
    body: {type: dynamic, mass: 0.35}
)");
  PhysicsWorld world(scene, PhysicsConfig{});
  const int pusher = *scene.Find("pusher"), can = *scene.Find("can");
  Eigen::Isometry3d X = scene.initial_world_poses()[pusher];
  for (int i = 0; i < 240; ++i) {
    X.translation().x() += 0.5 / 240.0;  // 0.5 m/s
    world.SetKinematicTarget(pusher, X);
    world.Step();
  }
  EXPECT_NEAR(world.world_pose(pusher).translation().x(), 0.2, 1e-9);
  EXPECT_GT(world.world_pose(can).translation().x(), 0.1) << "the can must have been pushed";
}

// A mug (the shipped mesh, 8 cm x 9.5 cm) falling at 10 m/s (a drop from 5 m) onto a 2 cm shelf
// with physics at 30 Hz, the slowest rate a scenario may ask for: it moves 33 cm a step, so
// between two discrete collision checks it passes the shelf entirely. Continuous collision
// detection stops it at the shelf.
// The lowest height of the mug's base over the second after it hit [m].
double LowestMugHeightFallingOntoAShelf(bool ccd) {
  static MeshCache meshes;
  const Scene scene = LoadSceneFromString(R"(
nodes:
  - name: shelf
    pose: {xyz: [0, 0, -0.01]}
    shape: {box: [4, 4, 0.02]}
    body: {type: static}
  - name: mug
    pose: {xyz: [0, 0, 0.2]}
    shape: {mesh: {file: )" + std::string(KITCHENSIM_SOURCE_DIR) +
                                              R"(/assets/meshes/mug_body.obj}}
    body: {type: dynamic, mass: 0.3, restitution: 0.15}
)",
                                          "shelf.yaml", meshes);
  PhysicsConfig config;
  config.rate_hz = 30;
  config.ccd = ccd;
  PhysicsWorld world(scene, config);
  const int mug = *scene.Find("mug");
  world.SetBodyState(mug, scene.initial_world_poses()[mug], Eigen::Vector3d(0, 0, -10),
                     Eigen::Vector3d::Zero());
  double lowest = 1.0;
  while (world.time() < 1.0) {
    world.Step();
    lowest = std::min(lowest, world.world_pose(mug).translation().z());
  }
  return lowest;
}

TEST(PhysicsWorldTest, AFastMugDoesNotTunnelThroughAThinShelf) {
  // without CCD the mug is gone (the test's premise); with it, it is stopped at the shelf's top
  // with its base at most 1 cm into the 2 cm slab (then it bounces, tumbling, on the shelf)
  EXPECT_LT(LowestMugHeightFallingOntoAShelf(false), -1.0);
  EXPECT_GT(LowestMugHeightFallingOntoAShelf(true), -0.01);
}

}  // namespace
}  // namespace kitchensim::sim
