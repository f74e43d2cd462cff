// The whole-episode benchmark of issue 7: the default scenario (the case study with its random
// fall) at its default sensor settings, full sensing: head stereo pair and palm camera rendered
// and localised, the microphone array synthesised and analysed, the task executive deciding, on
// one core. Reports the real-time factor (simulated time / wall time) and where the wall time
// goes: physics, rendering, perception, acoustics, decision (with its fuzzy rule bases), the arm
// and head controllers, and the rest (recorders, setup).
// In the same iteration it measures the episode's floor: a bare Bullet world stepping the same
// bodies (the scene's and the robot's, built by sim/, stepped by Bullet alone, no pose sync, no
// impacts, no sensors) as many steps as the episode took, plus a bare Embree loop casting as many
// primary rays at the same geometry (bench/common/bare_embree_kitchen.h), and as many shadow rays
// from such a frame's hits to the scene's lights. The ratio total/floor is what our code adds to
// the two libraries that do the work.
// A second configuration, the same episode with all three cameras at 160x120 (a quarter of the
// rays), shows what the factor owes to the camera settings.
//
//   build/bench/cli/episode_bench [--benchmark_repetitions=N]   (default 3 repetitions)

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "bench/common/bare_embree_kitchen.h"
#include "bench/common/ratio_reporter.h"
#include "cli/episode.h"
#include "cli/scenario.h"
#include "common/yaml_node.h"
#include "sim/physics/bullet_world.h"
#include "sim/physics/physics_world.h"
#include "sim/render/camera_config.h"
#include "sim/robot/robot_articulation.h"

namespace kitchensim::bench {
namespace {

// CPU time, as the episode's stages are measured: other load on the machine does not count.
double SecondsSince(double start_s) { return cli::ProcessCpuSeconds() - start_s; }

// The physics floor: the episode's bodies (robot held in its zero configuration by its motors, as
// an episode starts) stepped `steps` times by Bullet alone.
double BareBulletSeconds(const cli::Scenario& scenario, long steps) {
  sim::PhysicsWorld world(*scenario.scene, scenario.physics);
  const auto robots = sim::PlaceSceneRobots(world);
  auto& bullet = world.bullet().world();
  const double dt = world.dt();
  const double start = cli::ProcessCpuSeconds();
  for (long i = 0; i < steps; ++i) bullet.stepSimulation(dt, 0);
  return SecondsSince(start);
}

// The rendering floor: `rays` primary rays cast by bare Embree at the same geometry, as whole
// head-camera frames of the counter, one ray at a time or (packets) 4x4 rays at a time.
double BareEmbreeSeconds(const cli::Scenario& scenario, long rays, bool packets, long* hits) {
  const BareEmbreeKitchen bare(*scenario.scene);
  const sim::CameraRays frame(sim::DefaultCameraSpec("reference").model);
  const long per_frame = frame.pixel_count();
  const long frames = (rays + per_frame / 2) / per_frame;
  const double start = cli::ProcessCpuSeconds();
  for (long f = 0; f < frames; ++f) {
    *hits +=
        packets ? bare.CastPackets(frame, KitchenHeadView()) : bare.Cast(frame, KitchenHeadView());
  }
  return SecondsSince(start);
}

// The shadow-ray floor: `rays` shadow rays cast by bare Embree in packets of 16 (rtcOccluded16),
// those of whole head-camera frames of the counter (from every hit to each light), made before
// the clock starts.
double BareShadowSeconds(const cli::Scenario& scenario, long rays, long* blocked) {
  const BareEmbreeKitchen bare(*scenario.scene);
  const sim::CameraRays frame(sim::DefaultCameraSpec("reference").model);
  const BareEmbreeKitchen::ShadowPackets packets = bare.MakeShadowPackets(frame, KitchenHeadView());
  if (packets.count == 0) return 0.0;
  const long frames = (rays + packets.count / 2) / packets.count;
  const double start = cli::ProcessCpuSeconds();
  for (long f = 0; f < frames; ++f) *blocked += bare.CastShadows(packets);
  return SecondsSince(start);
}

// The stage times of one run of the episode, as benchmark counters.
cli::EpisodeSummary RunProfiled(const cli::Scenario& scenario, cli::EpisodeProfile* p,
                                bool every_frame = false, bool full_frames = false) {
  *p = cli::EpisodeProfile{};
  cli::EpisodeOverrides overrides;
  overrides.profile = p;
  overrides.render_every_frame = every_frame;
  overrides.full_frames = full_frames;
  return cli::RunEpisode(scenario, overrides, cli::EpisodeOutputs{});
}

void SetStageCounters(const cli::EpisodeProfile& p, double sim_s, benchmark::State& state) {
  state.counters["sim_s"] = sim_s;
  state.counters["total_s"] = p.total_s;
  state.counters["physics_s"] = p.physics_s;
  state.counters["render_s"] = p.render_s;
  state.counters["perception_s"] = p.perception_s;
  state.counters["acoustics_s"] = p.acoustics_s;
  state.counters["decision_s"] = p.decision_s;
  state.counters["motion_s"] = p.motion_s;
  state.counters["setup_s"] = p.setup_s;
  state.counters["steps"] = static_cast<double>(p.physics_steps);
  state.counters["rays"] = static_cast<double>(p.camera_rays);
  state.counters["shadow_rays"] = static_cast<double>(p.shadow_rays);
  state.counters["window_frames"] = static_cast<double>(p.window_frames);
  state.counters["window_fallbacks"] = static_cast<double>(p.window_fallbacks);
  state.counters["search_rays"] = static_cast<double>(p.search_rays);
  state.counters["cone_windows"] = static_cast<double>(p.cone_windows);
  state.counters["partial_rights"] = static_cast<double>(p.partial_rights);
}

// Runs `scenario` once per iteration and reports its stages.
void RunEpisodeBenchmark(benchmark::State& state, const cli::Scenario& scenario,
                         bool every_frame = false, bool full_frames = false) {
  cli::EpisodeProfile p;
  double sim_s = 0.0;
  for (auto _ : state) {
    const cli::EpisodeSummary s = RunProfiled(scenario, &p, every_frame, full_frames);
    sim_s = s.sim_time_s;
    benchmark::DoNotOptimize(s.impacts);
  }
  SetStageCounters(p, sim_s, state);
}

void BM_DefaultEpisode(benchmark::State& state) {
  static sim::MeshCache meshes;
  static const cli::Scenario scenario = cli::LoadScenario(cli::DefaultScenarioPath(), meshes);
  cli::EpisodeProfile p;
  double sim_s = 0.0;
  double floor_physics_s = 0.0;
  double floor_render_s = 0.0;
  double floor_packets_s = 0.0;
  double floor_shadow_s = 0.0;
  long hits = 0;
  for (auto _ : state) {
    const cli::EpisodeSummary s = RunProfiled(scenario, &p);
    sim_s = s.sim_time_s;
    benchmark::DoNotOptimize(s.impacts);
    floor_physics_s = BareBulletSeconds(scenario, p.physics_steps);
    floor_render_s = BareEmbreeSeconds(scenario, p.camera_rays, false, &hits);
    floor_packets_s = BareEmbreeSeconds(scenario, p.camera_rays, true, &hits);
    floor_shadow_s = BareShadowSeconds(scenario, p.shadow_rays, &hits);
  }
  benchmark::DoNotOptimize(hits);
  state.counters["floor_physics_s"] = floor_physics_s;
  state.counters["floor_render_s"] = floor_render_s;
  state.counters["floor_packets_s"] = floor_packets_s;
  state.counters["floor_shadow_s"] = floor_shadow_s;
  SetStageCounters(p, sim_s, state);
}

// The default episode under other render settings, stage by stage.
void RunDefaultEpisodeWith(benchmark::State& state, bool every_frame, bool full_frames) {
  static sim::MeshCache meshes;
  static const cli::Scenario scenario = cli::LoadScenario(cli::DefaultScenarioPath(), meshes);
  RunEpisodeBenchmark(state, scenario, every_frame, full_frames);
}

// The default episode as it ran before render on demand: every due frame of every camera
// rendered in full, read or not.
void BM_DefaultEpisodeEveryFrame(benchmark::State& state) {
  RunDefaultEpisodeWith(state, true, false);
}

// The default episode with render on demand but whole frames: no windows while tracking.
void BM_DefaultEpisodeFullFrames(benchmark::State& state) {
  RunDefaultEpisodeWith(state, false, true);
}

// The default scenario with every camera at 160x120, each keeping its rate, field of view and
// distortion.
void BM_QuarterRaysEpisode(benchmark::State& state) {
  static sim::MeshCache meshes;
  static const cli::Scenario scenario = [] {
    const YamlNode root = YamlNode::LoadFile(cli::DefaultScenarioPath());
    YAML::Node cameras = root.raw()["cameras"];
    for (const sim::CameraSpec& camera : cli::LoadScenario(root, meshes).cameras) {
      cameras[camera.name]["width_px"] = 160;
      cameras[camera.name]["height_px"] = 120;
    }
    return cli::LoadScenario(root, meshes);
  }();
  RunEpisodeBenchmark(state, scenario);
}
// Scenario 04: the carried can falls, the head searches where it was heard and finds it (T1):
// a search whose object lies in the sound's cone.
void BM_FallSearchEpisode(benchmark::State& state) {
  static sim::MeshCache meshes;
  static const cli::Scenario scenario = cli::LoadScenario(
      cli::DefaultScenarioPath().parent_path() / "04_carried_object_fell.yaml", meshes);
  RunEpisodeBenchmark(state, scenario);
}

BENCHMARK(BM_DefaultEpisode)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_DefaultEpisodeEveryFrame)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_DefaultEpisodeFullFrames)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_QuarterRaysEpisode)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_FallSearchEpisode)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace kitchensim::bench

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv,
      [](const kitchensim::bench::MedianReporter& r) {
        auto c = [&](const char* name) { return r.Counter("BM_DefaultEpisode", name); };
        const double total = c("total_s");
        if (total <= 0) return;
        // the factor and the stages of one configuration
        auto stages = [&](const char* benchmark) {
          auto k = [&](const char* name) { return r.Counter(benchmark, name); };
          const double t = k("total_s");
          std::printf("  simulated %.2f s in %.2f s wall: real-time factor %.2fx (target 20x)\n",
                      k("sim_s"), t, k("sim_s") / t);
          const double staged = k("physics_s") + k("render_s") + k("perception_s") +
                                k("acoustics_s") + k("decision_s") + k("motion_s");
          for (const char* stage :
               {"physics_s", "render_s", "perception_s", "acoustics_s", "decision_s", "motion_s"}) {
            std::printf("  %-13s %7.2f s  %5.1f %%\n", stage, k(stage), 100.0 * k(stage) / t);
          }
          std::printf("  %-13s %7.2f s  %5.1f %%\n", "other", t - staged, 100.0 * (t - staged) / t);
          std::printf("  (of which setup %.3f s; %.2f M camera rays, %.2f M shadow rays)\n",
                      k("setup_s"), 1e-6 * k("rays"), 1e-6 * k("shadow_rays"));
          std::printf(
              "  %.0f frames perceived in windows, %.0f window fallbacks to the whole frame\n",
              k("window_frames"), k("window_fallbacks"));
          std::printf("  %.2f M rays while searching after a sound, %.0f windows from its cone\n",
                      1e-6 * k("search_rays"), k("cone_windows"));
          std::printf("  %.0f whole left stereo frames with the right one in epipolar bands only\n",
                      k("partial_rights"));
        };
        std::printf(
            "\ndefault scenario, full sensing, one core, CPU time (medians of the "
            "repetitions):\n");
        stages("BM_DefaultEpisode");
        const double floor = c("floor_physics_s") + c("floor_render_s");
        std::printf("  floor: bare Bullet %.2f s + bare Embree %.2f s = %.2f s\n",
                    c("floor_physics_s"), c("floor_render_s"), floor);
        std::printf("  episode / floor %.2fx (target <= 1.5x)\n", total / floor);
        const double strict = c("floor_physics_s") + c("floor_packets_s");
        std::printf("  strict floor (Embree in 4x4 packets %.2f s): episode / floor %.2fx\n",
                    c("floor_packets_s"), total / strict);
        // the same, with the episode's shadow rays: every ray it cast
        const double every_ray = strict + c("floor_shadow_s");
        std::printf(
            "  floor of every ray cast (+ %.2f M shadow rays in packets, %.2f s = %.2f s): "
            "episode / floor %.2fx\n",
            1e-6 * c("shadow_rays"), c("floor_shadow_s"), every_ray, total / every_ray);
        std::printf("  %.0f physics steps (%.1f us each), %.2f M camera rays (%.1f ns each)\n",
                    c("steps"), 1e6 * c("physics_s") / c("steps"), 1e-6 * c("rays"),
                    1e9 * c("render_s") / c("rays"));
        if (r.Counter("BM_DefaultEpisodeEveryFrame", "total_s") > 0) {
          std::printf("\nthe same episode rendering every due frame (render on demand off):\n");
          stages("BM_DefaultEpisodeEveryFrame");
        }
        if (r.Counter("BM_DefaultEpisodeFullFrames", "total_s") > 0) {
          std::printf("\nthe same episode rendering whole frames while tracking (windows off):\n");
          stages("BM_DefaultEpisodeFullFrames");
        }
        if (r.Counter("BM_FallSearchEpisode", "total_s") > 0) {
          std::printf("\nscenario 04 (the carried can falls, found where it was heard):\n");
          stages("BM_FallSearchEpisode");
        }
        const double quarter = r.Counter("BM_QuarterRaysEpisode", "total_s");
        if (quarter <= 0) return;
        std::printf("\nthe same episode with every camera at 160x120 (%.2f M rays):\n",
                    1e-6 * r.Counter("BM_QuarterRaysEpisode", "rays"));
        stages("BM_QuarterRaysEpisode");
        std::printf("  default / quarter rays: %.2fx the wall time\n", total / quarter);
      },
      3);
}
