// The acoustics' share of an episode: the default scenario's world (6 s, the mug's fall,
// without the robot's task) run with its microphone array and without it, same seed, nothing
// written. The floor is the episode without audio, measured in the same run; the share is (with -
// without) / with. BM_EpisodeAudioShare times the audio inside the same loop instead. Issue 5 asks
// for at most 10 %.
//
//   build-*/bench/acoustics/episode_audio_bench [--benchmark_repetitions=N]

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "bench/common/ratio_reporter.h"
#include "cli/episode.h"
#include "cli/episode_audio.h"
#include "cli/scenario.h"
#include "common/random.h"
#include "sim/disturbances/disturbance_schedule.h"
#include "sim/physics/physics_world.h"
#include "sim/robot/robot_articulation.h"

namespace kitchensim::bench {
namespace {

const cli::Scenario& WithAudio() {
  static sim::MeshCache meshes;
  // the default kitchen's world and fall without the robot's task (whose cameras would dominate
  // and hide the acoustics' share): 6 s of physics, disturbances and the standing robot
  static const cli::Scenario scenario = [] {
    cli::Scenario s = cli::LoadScenario(cli::DefaultScenarioPath(), meshes);
    s.task.reset();
    s.duration_s = 6.0;
    return s;
  }();
  return scenario;
}

const cli::Scenario& WithoutAudio() {
  static const cli::Scenario scenario = [] {
    cli::Scenario s = WithAudio();
    s.audio.enabled = false;
    return s;
  }();
  return scenario;
}

void RunDefault(benchmark::State& state, const cli::Scenario& scenario) {
  long ticks = 0;
  for (auto _ : state) {
    const cli::EpisodeSummary s = cli::RunEpisode(scenario, {}, cli::EpisodeOutputs{});
    ticks = s.control_ticks;
    benchmark::DoNotOptimize(s.impacts);
  }
  state.counters["ticks"] = static_cast<double>(ticks);
}

// The default episode's loop (physics with its disturbances and the standing robot, audio per
// tick, as cli/episode.cpp runs them) with a clock around each: the audio's own time, free of
// the noise of two separate runs on a shared machine.
void BM_EpisodeAudioShare(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  const cli::Scenario& scenario = WithAudio();
  double audio_s = 0.0, total_s = 0.0;
  for (auto _ : state) {
    const auto start = Clock::now();
    double audio = 0.0;
    RandomStream random(scenario.seed);
    sim::PhysicsWorld world(*scenario.scene, scenario.physics);
    sim::DisturbanceSchedule disturbances(scenario.disturbances, random.Derive("disturbances"));
    disturbances.Begin(world);
    std::vector<std::unique_ptr<sim::RobotArticulation>> robots;
    for (int r = 0; r < static_cast<int>(scenario.scene->robots().size()); ++r) {
      sim::ArticulationConfig config;
      config.prefix = scenario.scene->robots()[r].prefix;
      robots.push_back(std::make_unique<sim::RobotArticulation>(
          world, r, *scenario.scene->robots()[r].description, config));
      robots.back()->ResetPositions(Eigen::VectorXd::Zero(robots.back()->num_joints()));
    }
    auto t0 = Clock::now();
    const auto mics = cli::EpisodeAudio::Create(scenario, scenario.seed, false);
    audio += std::chrono::duration<double>(Clock::now() - t0).count();
    const long ticks = std::lround(scenario.duration_s * scenario.control_rate_hz);
    std::size_t events = 0;
    for (long tick = 1; tick <= ticks; ++tick) {
      const double t_tick = tick / scenario.control_rate_hz;
      while (world.time() < t_tick - 1e-9) {
        disturbances.BeforeStep(world, world.time() + world.dt());
        world.Step();
        for (const auto& impact : world.TakeImpacts()) {
          t0 = Clock::now();
          mics->AddImpact(impact);
          audio += std::chrono::duration<double>(Clock::now() - t0).count();
        }
      }
      t0 = Clock::now();
      events += mics->Advance(t_tick, world.world_pose(mics->array_node())).size();
      audio += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    benchmark::DoNotOptimize(events);
    audio_s = audio;
    total_s = std::chrono::duration<double>(Clock::now() - start).count();
  }
  state.counters["audio_ms"] = 1e3 * audio_s;
  state.counters["share_pct"] = 100.0 * audio_s / total_s;
}

void BM_EpisodeWithAudio(benchmark::State& state) { RunDefault(state, WithAudio()); }
void BM_EpisodeWithoutAudio(benchmark::State& state) { RunDefault(state, WithoutAudio()); }

BENCHMARK(BM_EpisodeWithAudio)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly();
BENCHMARK(BM_EpisodeAudioShare)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly();
BENCHMARK(BM_EpisodeWithoutAudio)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly();

}  // namespace
}  // namespace kitchensim::bench

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv, [](const kitchensim::bench::MedianReporter& reporter) {
        const double with = reporter.Median("BM_EpisodeWithAudio");
        const double without = reporter.Median("BM_EpisodeWithoutAudio");
        if (with > 0 && without > 0) {
          std::printf("\ndefault episode, 6 s simulated (medians, CPU time):\n");
          std::printf("  with the microphone array   %8.1f ms\n", with);
          std::printf("  without (floor)             %8.1f ms\n", without);
          std::printf(
              "  acoustics' share            %8.1f %%  (synthesis, detection, localisation)\n",
              100.0 * (with - without) / with);
          std::printf(
              "  timed inside the loop       %8.1f ms  share %.1f %% (median of the repetitions)\n",
              reporter.Counter("BM_EpisodeAudioShare", "audio_ms"),
              reporter.Counter("BM_EpisodeAudioShare", "share_pct"));
        }
      });
}
