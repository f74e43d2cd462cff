#include "cli/commands/replay_command.h"

#include <algorithm>
#include <memory>

#include "cli/episode.h"
#include "cli/frame_options.h"
#include "cli/option_checks.h"
#include "cli/run_summary.h"
#include "cli/sweep/episode_draw.h"
#include "cli/sweep/episode_table.h"
#include "cli/sweep/sweep_manifest.h"
#include "cli/sweep/sweep_runner.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"

namespace kitchensim::cli {
namespace {

struct ReplayOptions {
  std::string dir;
  std::int64_t episode = 0;
  std::string policy;
  std::string out = "out/replay";
  FrameOptions frames;
};

}  // namespace

void AddReplayCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Run one episode of a sweep again with full traces (trace.csv, events.csv, run.json,\n"
      "summary.csv) and, with --frames, the camera frames perception got.\n"
      "Exit codes: 0 the episode's task succeeded, 3 it ran to its end but failed (every file\n"
      "is written), 2 invalid input or an unwritable output, 1 internal error (also when the\n"
      "replayed row differs from the sweep's: the run is not reproducible).");
  cmd->add_option("dir", options->dir, "The sweep's output folder (with sweep.json)")->required();
  cmd->add_option("--episode", options->episode, "Episode index (from 0)")
      ->required()
      ->check(WholeNumberIn("--episode", 0, kMaxEpisodes - 1));
  cmd->add_option("--policy", options->policy, "Policy (default: the sweep's first)");
  cmd->add_option("--out", options->out, "Folder for the run's outputs")->capture_default_str();
  AddFrameOptions(*cmd, options->frames);
  cmd->callback([options, &context] {
    const SweepSpec spec = ReadSweepManifest(options->dir);
    if (options->episode < 0 || options->episode >= spec.episodes) {
      throw InputError("<command line>", 0, "--episode",
                       "expected 0 to " + std::to_string(spec.episodes - 1) + ", found " +
                           std::to_string(options->episode));
    }
    const std::string policy = options->policy.empty() ? spec.policies.front() : options->policy;
    if (std::find(spec.policies.begin(), spec.policies.end(), policy) == spec.policies.end()) {
      throw InputError("<command line>", 0, "--policy", "the sweep has no policy '" + policy + "'");
    }
    sim::MeshCache meshes;
    const ScenarioTemplate scenario_template(spec.scenario, meshes);
    const EpisodeDraw draw = DrawEpisode(spec, options->episode);
    const Scenario scenario = scenario_template.Instantiate(spec, draw.values, meshes);
    EpisodeOverrides overrides;
    overrides.seed = draw.seed;
    overrides.policy = policy;
    EpisodeOutputs outputs;
    outputs.dir = options->out;
    CreateOutputFolder(outputs.dir);
    RemoveStaleTemporaryFiles(outputs.dir);
    const std::unique_ptr<FrameExporter> frames =
        MakeFrameExporter(options->frames, scenario, outputs.dir, context.err);
    outputs.frames = frames.get();
    const EpisodeSummary summary = RunEpisode(scenario, overrides, outputs);
    if (frames) frames->Finish();
    const std::string row = EpisodeRow(draw, policy, summary);
    WriteFileAtomically(outputs.dir / "summary.csv", CsvRow(EpisodeHeader(spec)) + row);

    const std::string recorded = FindSweepRow(spec, options->dir, options->episode, policy);
    context.out << "kitchensim replay: episode " << options->episode << " (" << policy << ", seed "
                << draw.seed << "): " << summary.outcome
                << (summary.failure_reason.empty() ? "" : " (" + summary.failure_reason + ")")
                << "\n  wrote " << (outputs.dir / "trace.csv").string() << ", events.csv, "
                << "run.json, summary.csv" << DescribeFrames(frames.get()) << "\n";
    if (recorded.empty()) {
      context.out << "  the sweep has no row for it yet: nothing to compare\n";
    } else if (recorded == row) {
      context.out << "  summary row identical to the sweep's\n";
    } else {
      context.err << "kitchensim replay: the summary row differs from the sweep's\n  sweep:  "
                  << recorded << "  replay: " << row;
      context.exit_code = 1;
      return;
    }
    if (summary.outcome != kSuccessOutcome) context.exit_code = kTaskFailedExitCode;
  });
}

}  // namespace kitchensim::cli
