#include "cli/commands/run_command.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/asset_argument.h"
#include "cli/episode.h"
#include "cli/frame_options.h"
#include "cli/load_warnings.h"
#include "cli/memory_file.h"
#include "cli/option_checks.h"
#include "cli/run_summary.h"
#include "cli/scenario.h"
#include "cli/sweep/episode_table.h"
#include "common/atomic_file.h"
#include "common/input_error.h"

namespace kitchensim::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string out = "out/run";
  std::string policy = "none";
  FrameOptions frames;
  std::string memory_in, memory_out;
  bool render_every_frame = false;
  bool full_frames = false;
};

void PrintSummary(const Scenario& scenario, const EpisodeSummary& s, double wall_s,
                  std::ostream& out) {
  char line[256];
  out << "kitchensim run: " << scenario.name << " (seed " << s.seed << ")\n";
  std::snprintf(line, sizeof(line), "  simulated %.2f s in %.2f s wall (%.1fx real time)\n",
                s.sim_time_s, wall_s, wall_s > 0 ? s.sim_time_s / wall_s : 0.0);
  out << line;
  out << "  outcome: " << s.outcome
      << (s.failure_reason.empty() ? "" : " (" + s.failure_reason + ")") << "\n";
  out << "  physics steps: " << s.physics_steps << ", control ticks: " << s.control_ticks
      << ", impacts: " << s.impacts << ", disturbances: " << s.disturbances << "\n";
  if (scenario.task) {
    std::snprintf(line, sizeof(line),
                  "  task: %d transitions, %d switches, %d corrections, %d collisions, "
                  "object %.3f m from B\n",
                  s.transitions, s.switches, s.corrections, s.collisions, s.place_error_m);
    out << line;
  }
  for (const auto& [name, value] : s.sampled) {
    std::snprintf(line, sizeof(line), "  sampled %s = %.4g\n", name.c_str(), value);
    out << line;
  }
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one episode of a scenario and write its outputs: trace.csv, events.csv, run.json,\n"
      "summary.csv (one row, the columns of a sweep's episodes.csv) and, with --frames, the\n"
      "camera frames perception got.\n"
      "Exit codes: 0 the task succeeded (or the scenario has none), 3 the episode ran to its\n"
      "end but the task failed (every file is written), 2 invalid input or an unwritable\n"
      "output, 1 internal error.");
  cmd->add_option("scenario", options->scenario,
                  "Scenario file (YAML); without it the default scenario shipped in assets")
      ->transform(AssetArgument());
  cmd->add_option("--seed", options->seed, "Episode seed (overrides the scenario's)")
      ->check(SeedValue("--seed"));
  cmd->add_option("--duration", options->duration_s, "Simulated duration in seconds")
      ->check(NumberIn("--duration", 1e-3, kMaxDurationS, "s"));
  cmd->add_option("--out", options->out, "Output folder for the files above")
      ->capture_default_str();
  cmd->add_option("--policy", options->policy,
                  "Decision policy of the task: global, local, random, or one of the task file's "
                  "policies such as head-only, hand-only (none: the scenario's)")
      ->capture_default_str();
  AddFrameOptions(*cmd, options->frames);
  cmd->add_option("--memory-in", options->memory_in,
                  "Start each skill's memory factor m from this file (CSV skill,memory_factor, "
                  "as --memory-out writes it): learning across a sequence of episodes");
  cmd->add_option("--memory-out", options->memory_out,
                  "Write every skill's memory factor at the end of the episode to this file");
  cmd->add_flag("--render-every-frame", options->render_every_frame,
                "Render every due camera frame in full, whether a skill can read it or not "
                "(render on demand off), to compare against");
  cmd->add_flag("--full-frames", options->full_frames,
                "Render whole frames while a camera tracks the object, not the window perception "
                "reads (windows off): the same measurements, to compare against");
  cmd->callback([options, &context] {
    const std::filesystem::path path = options->scenario.empty()
                                           ? DefaultScenarioPath()
                                           : std::filesystem::path(options->scenario);
    sim::MeshCache meshes;
    const Scenario scenario = LoadScenario(path, meshes);
    PrintUrdfWarnings(*scenario.scene, context.err);
    CheckPolicy(scenario, options->policy);
    EpisodeOutputs outputs;
    outputs.dir = options->out;
    CreateOutputFolder(outputs.dir);
    RemoveStaleTemporaryFiles(outputs.dir);
    const std::unique_ptr<FrameExporter> frames =
        MakeFrameExporter(options->frames, scenario, outputs.dir, context.err);
    outputs.frames = frames.get();
    const auto start = std::chrono::steady_clock::now();
    EpisodeOverrides overrides;
    overrides.seed = options->seed;
    overrides.duration_s = options->duration_s;
    overrides.policy = options->policy;
    overrides.render_every_frame = options->render_every_frame;
    overrides.full_frames = options->full_frames;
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
    if (frames) frames->Finish();
    if (!options->memory_out.empty()) WriteMemoryFile(options->memory_out, s.memory);
    WriteRunSummary(outputs.dir / "summary.csv", s);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    PrintSummary(scenario, s, wall_s, context.out);
    context.out << "  wrote " << (outputs.dir / "trace.csv").string() << ", events.csv, "
                << "run.json, summary.csv" << DescribeFrames(frames.get()) << "\n";
    if (s.outcome != kSuccessOutcome) context.exit_code = kTaskFailedExitCode;
  });
}

}  // namespace kitchensim::cli
