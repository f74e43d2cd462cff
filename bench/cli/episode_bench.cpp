// The whole-episode benchmark of issue 7: the default scenario (the case study with its random
// fall) at its default sensor settings, full sensing: head stereo pair and palm camera rendered
// and localised, the microphone array synthesised and analysed, the task executive deciding, on
// one core. Reports the real-time factor (simulated time / wall time) and where the wall time
// goes: physics, rendering, perception, acoustics, decision and the rest (recorders, setup).
//
//   build/bench/cli/episode_bench [--benchmark_repetitions=N]   (default 3 repetitions)

#include <benchmark/benchmark.h>

#include <cstdio>

#include "bench/common/ratio_reporter.h"
#include "cli/episode.h"
#include "cli/scenario.h"

namespace kitchensim::bench {
namespace {

void BM_DefaultEpisode(benchmark::State& state) {
  static sim::MeshCache meshes;
  static const cli::Scenario scenario = cli::LoadScenario(cli::DefaultScenarioPath(), meshes);
  cli::EpisodeProfile p;
  double sim_s = 0.0;
  for (auto _ : state) {
    p = cli::EpisodeProfile{};
    cli::EpisodeOverrides overrides;
    overrides.profile = &p;
    const cli::EpisodeSummary s = cli::RunEpisode(scenario, overrides, cli::EpisodeOutputs{});
    sim_s = s.sim_time_s;
    benchmark::DoNotOptimize(s.impacts);
  }
  state.counters["sim_s"] = sim_s;
  state.counters["total_s"] = p.total_s;
  state.counters["physics_s"] = p.physics_s;
  state.counters["render_s"] = p.render_s;
  state.counters["perception_s"] = p.perception_s;
  state.counters["acoustics_s"] = p.acoustics_s;
  state.counters["decision_s"] = p.decision_s;
  state.counters["steps"] = static_cast<double>(p.physics_steps);
  state.counters["rays"] = static_cast<double>(p.camera_rays);
}
BENCHMARK(BM_DefaultEpisode)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace kitchensim::bench

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv,
      [](const kitchensim::bench::MedianReporter& r) {
        auto c = [&](const char* name) { return r.Counter("BM_DefaultEpisode", name); };
        const double total = c("total_s");
        if (total <= 0) return;
        std::printf("\ndefault scenario, full sensing, one core (medians of the repetitions):\n");
        std::printf("  simulated %.2f s in %.2f s wall: real-time factor %.2fx (target 20x)\n",
                    c("sim_s"), total, c("sim_s") / total);
        const double staged =
            c("physics_s") + c("render_s") + c("perception_s") + c("acoustics_s") + c("decision_s");
        for (const char* stage :
             {"physics_s", "render_s", "perception_s", "acoustics_s", "decision_s"}) {
          std::printf("  %-13s %7.2f s  %5.1f %%\n", stage, c(stage), 100.0 * c(stage) / total);
        }
        std::printf("  %-13s %7.2f s  %5.1f %%\n", "other", total - staged,
                    100.0 * (total - staged) / total);
        std::printf("  %.0f physics steps (%.1f us each), %.2f M camera rays (%.1f ns each)\n",
                    c("steps"), 1e6 * c("physics_s") / c("steps"), 1e-6 * c("rays"),
                    1e9 * c("render_s") / c("rays"));
      },
      3);
}
