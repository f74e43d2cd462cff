// The acoustics' share of an episode: the default scenario's world (6 s, the mug's fall,
// without the robot's task) run with its microphone array and without it, same seed, nothing
// written. The floor is the episode without audio, measured in the same run; the share is (with -
// without) / with. BM_EpisodeAudioShare times the audio inside the same run instead. Issue 5 asks
// for at most 10 %.
//
//   build-*/bench/acoustics/episode_audio_bench [--benchmark_repetitions=N]

#include <benchmark/benchmark.h>

#include <cstdio>

#include "bench/common/ratio_reporter.h"
#include "cli/episode.h"
#include "cli/scenario.h"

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

// The same episode with its stages timed (cli::EpisodeProfile): the audio's own time inside
// the one run, free of the noise of two separate runs on a shared machine.
void BM_EpisodeAudioShare(benchmark::State& state) {
  cli::EpisodeProfile p;
  for (auto _ : state) {
    p = cli::EpisodeProfile{};
    cli::EpisodeOverrides overrides;
    overrides.profile = &p;
    const cli::EpisodeSummary s = cli::RunEpisode(WithAudio(), overrides, cli::EpisodeOutputs{});
    benchmark::DoNotOptimize(s.impacts);
  }
  state.counters["audio_ms"] = 1e3 * p.acoustics_s;
  state.counters["share_pct"] = 100.0 * p.acoustics_s / p.total_s;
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
