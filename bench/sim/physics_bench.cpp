// Physics benchmark: our PhysicsWorld stepping the default kitchen (pose sync, impact
// detection) against a bare Bullet world stepping the same bodies, built here directly with
// Bullet calls; and the kitchen with its robot (issue 3): our step with what an episode reads
// every step (impacts, the arm's contacts, the pads) against Bullet alone stepping the same
// multibody and bodies (built by sim/, then stepped with nothing around it). Prints the ratios
// of the medians and the physics-only real-time factors.
//
//   build/bench/sim/physics_bench [--benchmark_repetitions=N]

#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "bench/common/ratio_reporter.h"
#include "sim/physics/bullet_conversions.h"
#include "sim/physics/bullet_world.h"
#include "sim/physics/collision_shapes.h"
#include "sim/physics/physics_monitor.h"
#include "sim/physics/physics_world.h"
#include "sim/robot/robot_articulation.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::bench {
namespace {

constexpr int kStepsPerIteration = 240;  // one simulated second at 240 Hz

const sim::Scene& Kitchen() {
  static sim::MeshCache meshes;
  static const sim::Scene scene = sim::LoadScene(
      std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml", meshes);
  return scene;
}

// The floor: the same bodies, shapes, masses and materials, added straight to a Bullet world
// and stepped with nothing around it.
class BareBulletKitchen {
 public:
  explicit BareBulletKitchen(const sim::Scene& scene) {
    const sim::PhysicsConfig config;
    auto& world = bullet_.world();
    world.setGravity(sim::ToBullet(scene.gravity()));
    world.getSolverInfo().m_numIterations = config.solver_iterations;
    for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
      const sim::SceneNode& n = scene.node(i);
      const Eigen::Isometry3d& X_WN = scene.initial_world_poses()[i];
      if (!n.shape) continue;
      const int owner = scene.BodyOwner(i);
      if (owner < 0 || owner != i || n.body->type == sim::BodySpec::Type::kStatic) {
        if (owner >= 0 && (owner != i || n.body->type != sim::BodySpec::Type::kStatic)) {
          continue;  // attached shapes: the owner carries them (kitchen props have none but
                     // mug handles and the pan handle, which ride as compound children below)
        }
        auto* object = new btCollisionObject();
        object->setCollisionShape(
            sim::MakeStaticShape(*n.shape, config.collision_margin_m, bullet_));
        object->setWorldTransform(sim::ToBullet(X_WN));
        world.addCollisionObject(object, btBroadphaseProxy::StaticFilter,
                                 btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
        bullet_.static_objects.emplace_back(object);
        continue;
      }
      // a moving body: its own shape plus attached children as one compound
      std::vector<std::pair<const sim::Shape*, Eigen::Isometry3d>> parts;
      for (int j = i; j < static_cast<int>(scene.nodes().size()); ++j) {
        if (scene.node(j).shape && scene.BodyOwner(j) == i) {
          parts.emplace_back(&*scene.node(j).shape,
                             X_WN.inverse() * scene.initial_world_poses()[j]);
        }
      }
      const bool dynamic = n.body->type == sim::BodySpec::Type::kDynamic;
      const sim::CompositeMass mass = sim::ComputeCompositeMass(parts, n.body->mass_kg);
      btCollisionShape* shape;
      if (parts.size() == 1 && mass.X_NC.matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-12)) {
        shape = sim::MakeMovingShape(*parts[0].first, config.collision_margin_m, bullet_);
      } else {
        auto compound = std::make_unique<btCompoundShape>();
        for (const auto& [s, X_NS] : parts) {
          compound->addChildShape(sim::ToBullet(mass.X_NC.inverse() * X_NS),
                                  sim::MakeMovingShape(*s, config.collision_margin_m, bullet_));
        }
        shape = bullet_.Own(std::move(compound));
      }
      btRigidBody::btRigidBodyConstructionInfo info(
          dynamic ? n.body->mass_kg : 0.0, nullptr, shape,
          dynamic ? sim::ToBullet(mass.principal_inertia) : btVector3(0, 0, 0));
      info.m_startWorldTransform = sim::ToBullet(X_WN * mass.X_NC);
      info.m_friction = n.body->friction;
      info.m_rollingFriction = n.body->rolling_friction;
      info.m_restitution = n.body->restitution;
      sim::BulletBody b;
      b.body = std::make_unique<btRigidBody>(info);
      if (!dynamic) {
        b.body->setCollisionFlags(b.body->getCollisionFlags() |
                                  btCollisionObject::CF_KINEMATIC_OBJECT);
        b.body->setActivationState(DISABLE_DEACTIVATION);
      }
      world.addRigidBody(b.body.get());
      bullet_.bodies.push_back(std::move(b));
    }
  }
  void Step(double dt) { bullet_.world().stepSimulation(dt, 0); }

 private:
  sim::BulletWorld bullet_;
};

void BM_BareBullet(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    BareBulletKitchen world(Kitchen());
    state.ResumeTiming();
    for (int i = 0; i < kStepsPerIteration; ++i) world.Step(1.0 / 240.0);
  }
  state.counters["sim_s"] = 1.0;
}

void BM_KitchenWorld(benchmark::State& state) {
  std::size_t impacts = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::PhysicsWorld world(Kitchen(), sim::PhysicsConfig{});
    state.ResumeTiming();
    for (int i = 0; i < kStepsPerIteration; ++i) {
      world.Step();
      impacts += world.TakeImpacts().size();
    }
  }
  benchmark::DoNotOptimize(impacts);
  state.counters["sim_s"] = 1.0;
}

// The kitchen's world with its robot, held in its zero configuration by the joint motors as an
// episode starts.
struct KitchenWithRobot {
  sim::PhysicsWorld world{Kitchen(), sim::PhysicsConfig{}};
  std::vector<std::unique_ptr<sim::RobotArticulation>> robots = sim::PlaceSceneRobots(world);
};

void BM_BareBulletWithRobot(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    KitchenWithRobot k;
    auto& bullet = k.world.bullet().world();
    state.ResumeTiming();
    for (int i = 0; i < kStepsPerIteration; ++i) bullet.stepSimulation(1.0 / 240.0, 0);
  }
  state.counters["sim_s"] = 1.0;
}

// The same floor with Bullet's solver at the iterations an idle step now gets
// (PhysicsConfig::free_solver_iterations): the floor of the work a step without a grasp does.
void BM_BareBulletWithRobotFreeIterations(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    KitchenWithRobot k;
    auto& bullet = k.world.bullet().world();
    bullet.getSolverInfo().m_numIterations = k.world.config().free_solver_iterations;
    state.ResumeTiming();
    for (int i = 0; i < kStepsPerIteration; ++i) bullet.stepSimulation(1.0 / 240.0, 0);
  }
  state.counters["sim_s"] = 1.0;
}

void BM_KitchenWorldWithRobot(benchmark::State& state) {
  std::size_t seen = 0;
  for (auto _ : state) {
    state.PauseTiming();
    KitchenWithRobot k;
    state.ResumeTiming();
    for (int i = 0; i < kStepsPerIteration; ++i) {
      k.world.Step();
      seen += k.world.TakeImpacts().size();
      for (const auto& robot : k.robots) seen += robot->Contacts().size() + robot->Pads().size();
    }
  }
  benchmark::DoNotOptimize(seen);
  state.counters["sim_s"] = 1.0;
}

// This thread's CPU time: on a shared machine a wall clock also counts the time the thread
// waited for a core, which lands on the step or the check at random.
struct ThreadCpuClock {
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<ThreadCpuClock, duration>;
  static time_point now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return time_point(duration(std::int64_t{t.tv_sec} * 1000000000 + t.tv_nsec));
  }
};

// The physics monitor's cost (issue 18) as a fraction of the steps it watches, both timed in
// the same loop: the kitchen with its robot and every prop, a mug dropped onto the counter at
// the start of each simulated second so that contacts come and go.
void BM_PhysicsMonitorCost(benchmark::State& state) {
  using Clock = ThreadCpuClock;
  Clock::duration stepping{}, checking{};
  std::size_t faults = 0;
  for (auto _ : state) {
    state.PauseTiming();
    KitchenWithRobot k;
    sim::PhysicsMonitor monitor(k.world);
    const int mug = *Kitchen().Find("white_mug");
    Eigen::Isometry3d X = Kitchen().initial_world_poses()[mug];
    X.translation().z() += 0.3;
    k.world.SetBodyState(mug, X, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 3, 0));
    state.ResumeTiming();
    for (int i = 0; i < kStepsPerIteration; ++i) {
      const Clock::time_point t0 = Clock::now();
      k.world.Step();
      const Clock::time_point t1 = Clock::now();
      faults += monitor.Check().has_value();
      checking += Clock::now() - t1;
      stepping += t1 - t0;
    }
  }
  benchmark::DoNotOptimize(faults);
  state.counters["monitor_fraction"] =
      std::chrono::duration<double>(checking) / std::chrono::duration<double>(stepping);
  state.counters["monitor_us_per_step"] = benchmark::Counter(
      std::chrono::duration<double, std::micro>(checking).count() / kStepsPerIteration,
      benchmark::Counter::kAvgIterations);
  state.counters["faults"] = static_cast<double>(faults);
}

BENCHMARK(BM_BareBullet)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK(BM_PhysicsMonitorCost)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_KitchenWorld)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_BareBulletWithRobot)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_BareBulletWithRobotFreeIterations)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_KitchenWorldWithRobot)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace kitchensim::bench

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv, [](const kitchensim::bench::MedianReporter& reporter) {
        const double bare = reporter.Median("BM_BareBullet");
        const double ours = reporter.Median("BM_KitchenWorld");
        if (bare > 0 && ours > 0) {
          std::printf("\nphysics, default kitchen, 1 s simulated at 240 Hz (medians of 9):\n");
          std::printf("  bare Bullet world   %8.2f ms\n", bare);
          std::printf("  kitchensim world    %8.2f ms\n", ours);
          std::printf("  ratio ours / bare   %8.3f  (target <= 1.15)\n", ours / bare);
          std::printf("  physics-only real-time factor on one core: %.1fx\n", 1000.0 / ours);
        }
        const double bare_robot = reporter.Median("BM_BareBulletWithRobot");
        const double ours_robot = reporter.Median("BM_KitchenWorldWithRobot");
        if (bare_robot > 0 && ours_robot > 0) {
          std::printf("\nthe kitchen with its robot (multibody held by its motors), same steps:\n");
          std::printf("  bare Bullet world   %8.2f ms\n", bare_robot);
          std::printf("  kitchensim world    %8.2f ms (impacts, arm contacts, pads)\n", ours_robot);
          std::printf("  ratio ours / bare   %8.3f  (target <= 1.15)\n", ours_robot / bare_robot);
          std::printf("  physics-only real-time factor on one core: %.1fx\n", 1000.0 / ours_robot);
          const double bare_free = reporter.Median("BM_BareBulletWithRobotFreeIterations");
          if (bare_free > 0) {
            std::printf("  bare Bullet at the idle step's iterations %8.2f ms: ours / that %.3f\n",
                        bare_free, ours_robot / bare_free);
          }
        }
        const double fraction = reporter.Counter("BM_PhysicsMonitorCost", "monitor_fraction");
        if (fraction > 0) {
          std::printf("\nthe physics monitor on the kitchen with its robot and a dropped mug:\n");
          std::printf("  %.2f us per step, %.2f %% of stepping (target <= 2 %%), %g faults\n",
                      reporter.Counter("BM_PhysicsMonitorCost", "monitor_us_per_step"),
                      100.0 * fraction, reporter.Counter("BM_PhysicsMonitorCost", "faults"));
        }
      });
}
