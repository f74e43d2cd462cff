// Sweep throughput and memory: episodes per second with --jobs 1 against --jobs 2 (the floor is
// the one-thread run of the same sweep in the same process run), peak RSS per extra job, and
// what re-loading an episode's scenario costs against loading it with its scene.
//
// Each sweep runs in a forked child so that its peak RSS (wait4's ru_maxrss) is its own.

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "bench/common/ratio_reporter.h"
#include "cli/episode.h"
#include "cli/scenario.h"
#include "cli/sweep/episode_draw.h"
#include "cli/sweep/sweep_runner.h"
#include "cli/sweep/sweep_spec.h"

namespace kitchensim::bench {
namespace {

namespace fs = std::filesystem;
using cli::SweepSpec;

// Short episodes (1.5 to 2.5 s of the case study), enough of them that the serial parts (loading,
// the aggregate) and the last episode running alone are a small share, as in a real sweep.
constexpr int kEpisodes = 32;

fs::path BenchDir() { return fs::temp_directory_path() / "kitchensim_sweep_bench"; }

SweepSpec BenchSpec() {
  fs::create_directories(BenchDir());
  const fs::path file = BenchDir() / "sweep.yaml";
  std::ofstream(file) << "scenario: " << KITCHENSIM_SOURCE_DIR
                      << "/assets/scenarios/default.yaml\nepisodes: " << kEpisodes
                      << "\nseed: 3\nparameters:\n  duration_s: {uniform: [1.5, 2.5]}\n"
                         "  disturbances[0].drop.time: {uniform: [0.2, 1.0]}\n";
  return cli::LoadSweepSpec(file);
}

void BM_Sweep(benchmark::State& state) {
  const SweepSpec spec = BenchSpec();
  const int jobs = static_cast<int>(state.range(0));
  double peak_rss_mib = 0.0;
  for (auto _ : state) {
    const fs::path out = BenchDir() / ("out_" + std::to_string(jobs));
    fs::remove_all(out);
    const auto start = std::chrono::steady_clock::now();
    const pid_t child = ::fork();
    if (child == 0) {
      cli::SweepOptions options;
      options.jobs = jobs;
      options.out = out;
      const cli::SweepReport report = cli::RunSweep(spec, options);
      ::_exit(report.finished ? 0 : 1);
    }
    int status = 0;
    rusage usage{};
    ::wait4(child, &status, 0, &usage);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) state.SkipWithError("sweep failed");
    state.SetIterationTime(wall_s);
    peak_rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
  }
  state.counters["episodes_per_s"] = benchmark::Counter(
      kEpisodes * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MiB"] = peak_rss_mib;
}
BENCHMARK(BM_Sweep)->Arg(1)->Arg(2)->UseManualTime()->Iterations(1)->Repetitions(3)->Unit(
    benchmark::kSecond);

// What a sweep pays per episode to make its scenario: parse the base text, set the values, run
// the scenario loader with the base scene shared...
void BM_InstantiateScenario(benchmark::State& state) {
  const SweepSpec spec = BenchSpec();
  sim::MeshCache meshes;
  const cli::ScenarioTemplate base(spec.scenario, meshes);
  const cli::EpisodeDraw draw = cli::DrawEpisode(spec, 0);
  for (auto _ : state) benchmark::DoNotOptimize(base.Instantiate(spec, draw.values, meshes));
}
BENCHMARK(BM_InstantiateScenario)->Repetitions(3)->Unit(benchmark::kMicrosecond);

// ...against loading the scenario and its scene from the files (with a warm mesh cache).
void BM_LoadScenarioWithScene(benchmark::State& state) {
  const SweepSpec spec = BenchSpec();
  sim::MeshCache meshes;
  for (auto _ : state) benchmark::DoNotOptimize(cli::LoadScenario(spec.scenario, meshes));
}
BENCHMARK(BM_LoadScenarioWithScene)->Repetitions(3)->Unit(benchmark::kMicrosecond);

// What one sweep episode costs before its first control tick: its scenario instantiated from
// the template, the world, the sensors and the task built, the robot placed, and one tick run
// (10 ms of simulated time: a handful of physics steps and each camera's first frame). The rest
// of an episode is stepping; this is the share a sweep pays per episode for setup.
void BM_EpisodeSetup(benchmark::State& state) {
  const SweepSpec spec = BenchSpec();
  sim::MeshCache meshes;
  const cli::ScenarioTemplate base(spec.scenario, meshes);
  const cli::EpisodeDraw draw = cli::DrawEpisode(spec, 0);
  cli::EpisodeOverrides overrides;
  overrides.duration_s = 0.01;
  const cli::EpisodeOutputs outputs{};
  for (auto _ : state) {
    const cli::Scenario scenario = base.Instantiate(spec, draw.values, meshes);
    benchmark::DoNotOptimize(cli::RunEpisode(scenario, overrides, outputs));
  }
}
BENCHMARK(BM_EpisodeSetup)->Repetitions(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kitchensim::bench

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv, [](const kitchensim::bench::MedianReporter& reporter) {
        const double rate1 = reporter.Counter("BM_Sweep/1/", "episodes_per_s");
        const double rate2 = reporter.Counter("BM_Sweep/2/", "episodes_per_s");
        const double rss1 = reporter.Counter("BM_Sweep/1/", "peak_rss_MiB");
        const double rss2 = reporter.Counter("BM_Sweep/2/", "peak_rss_MiB");
        const double instantiate = reporter.RealMedian("BM_InstantiateScenario");
        const double load = reporter.RealMedian("BM_LoadScenarioWithScene");
        std::printf(
            "\nsweep: --jobs 1 %.2f episodes/s, --jobs 2 %.2f episodes/s: speed-up %.2fx "
            "(target >= 1.85x on 2 idle cores)\n",
            rate1, rate2, rate1 > 0 ? rate2 / rate1 : 0.0);
        std::printf(
            "sweep: peak RSS --jobs 1 %.1f MiB, --jobs 2 %.1f MiB: %.1f MiB per extra job\n", rss1,
            rss2, rss2 - rss1);
        std::printf(
            "sweep: per-episode scenario instantiation %.0f us vs full load with scene %.0f us "
            "(%.2fx)\n",
            instantiate, load, load > 0 ? instantiate / load : 0.0);
        std::printf(
            "sweep: per-episode setup (scenario, world, sensors, task, first tick) %.1f ms\n",
            reporter.Median("BM_EpisodeSetup"));
      });
}
