#include "cli/commands/run_command.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/episode.h"
#include "cli/memory_file.h"
#include "cli/option_checks.h"
#include "cli/scenario.h"
#include "common/input_error.h"

namespace kitchensim::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string out = "out/run";
  std::string policy = "none";
  std::string memory_in, memory_out;
};

}  // namespace

void AddRunCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one episode of a scenario and write its outputs");
  cmd->add_option("scenario", options->scenario,
                  "Scenario file (YAML); without it the default scenario shipped in assets");
  cmd->add_option("--seed", options->seed, "Episode seed (overrides the scenario's)")
      ->check(SeedValue("--seed"));
  cmd->add_option("--duration", options->duration_s, "Simulated duration in seconds")
      ->check(NumberIn("--duration", 1e-3, kMaxDurationS, "s"));
  cmd->add_option("--out", options->out, "Output folder for trace.csv, events.csv, run.json")
      ->capture_default_str();
  cmd->add_option("--policy", options->policy,
                  "Decision policy of the task: global, local, random, or one of the task file's "
                  "policies such as head-only, hand-only (none: the scenario's)")
      ->capture_default_str();
  cmd->add_option("--memory-in", options->memory_in,
                  "Start each skill's memory factor m from this file (CSV skill,memory_factor, "
                  "as --memory-out writes it): learning across a sequence of episodes");
  cmd->add_option("--memory-out", options->memory_out,
                  "Write every skill's memory factor at the end of the episode to this file");
  cmd->callback([options, &context] {
    const std::filesystem::path path = options->scenario.empty()
                                           ? DefaultScenarioPath()
                                           : std::filesystem::path(options->scenario);
    sim::MeshCache meshes;
    const Scenario scenario = LoadScenario(path, meshes);
    CheckPolicy(scenario, options->policy);
    EpisodeOutputs outputs;
    outputs.dir = options->out;
    const auto start = std::chrono::steady_clock::now();
    EpisodeOverrides overrides;
    overrides.seed = options->seed;
    overrides.duration_s = options->duration_s;
    overrides.policy = options->policy;
    if (!options->memory_in.empty() || !options->memory_out.empty()) {
      if (!scenario.task) {
        throw InputError("<command line>", 0, "--memory-in",
                         "the scenario has no task whose skills have memory factors");
      }
    }
    if (!options->memory_in.empty()) {
      overrides.memory = ReadMemoryFile(options->memory_in, scenario.task->model->library());
    }
    const EpisodeSummary s = RunEpisode(scenario, overrides, outputs);
    if (!options->memory_out.empty()) WriteMemoryFile(options->memory_out, s.memory);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    char line[256];
    context.out << "kitchensim run: " << scenario.name << " (seed " << s.seed << ")\n";
    std::snprintf(line, sizeof(line), "  simulated %.2f s in %.2f s wall (%.1fx real time)\n",
                  s.sim_time_s, wall_s, wall_s > 0 ? s.sim_time_s / wall_s : 0.0);
    context.out << line;
    context.out << "  outcome: " << s.outcome
                << (s.failure_reason.empty() ? "" : " (" + s.failure_reason + ")") << "\n";
    context.out << "  physics steps: " << s.physics_steps << ", control ticks: " << s.control_ticks
                << ", impacts: " << s.impacts << ", disturbances: " << s.disturbances << "\n";
    if (scenario.task) {
      std::snprintf(line, sizeof(line),
                    "  task: %d transitions, %d switches, %d corrections, %d collisions, "
                    "object %.3f m from B\n",
                    s.transitions, s.switches, s.corrections, s.collisions, s.place_error_m);
      context.out << line;
    }
    for (const auto& [name, value] : s.sampled) {
      std::snprintf(line, sizeof(line), "  sampled %s = %.4g\n", name.c_str(), value);
      context.out << line;
    }
    context.out << "  wrote " << (outputs.dir / "trace.csv").string() << ", "
                << (outputs.dir / "events.csv").string() << ", "
                << (outputs.dir / "run.json").string() << "\n";
    if (s.outcome == "failed") context.exit_code = 1;
  });
}

}  // namespace kitchensim::cli
