#include "cli/commands/sweep_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/asset_argument.h"
#include "cli/option_checks.h"
#include "cli/sweep/sweep_runner.h"
#include "cli/sweep/sweep_spec.h"
#include "common/atomic_file.h"
#include "common/input_error.h"

namespace kitchensim::cli {
namespace {

struct SweepCommandOptions {
  std::string spec;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out = "out/sweep";
  std::string shard;
  bool traces = false;
  bool full_frames = false;
  std::optional<double> wall_limit_s;
};

// "K/N" with 0 <= K < N.
std::pair<int, int> ParseShard(const std::string& text, const std::string& source) {
  int k = -1, n = 0;
  char slash = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &rest) != 3 || slash != '/' || n < 1 ||
      k < 0 || k >= n) {
    throw InputError(source, 0, "--shard",
                     "expected K/N with 0 <= K < N (K is 0-based, like a Slurm array "
                     "--array=0-(N-1)), found '" +
                         text + "'");
  }
  return {k, n};
}

// The shard from --shard, else from a Slurm job array, else the whole sweep.
std::pair<int, int> ResolveShard(const std::string& option) {
  if (!option.empty()) return ParseShard(option, "<command line>");
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id && count) {
    return ParseShard(std::string(id) + "/" + count,
                      "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT (submit with --array=0-(N-1))");
  }
  return {0, 1};
}

}  // namespace

void AddSweepCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<SweepCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run (or resume) a Monte-Carlo sweep: episodes.csv, aggregate.csv, sweep.json. Each row's\n"
      "configuration_hash is the one its replay's run.json has. Exit codes: 0 the sweep ran\n"
      "(whatever its episodes' outcomes), 2 invalid input or an unwritable output, 1 internal\n"
      "error.");
  cmd->add_option("spec", options->spec, "Sweep file (YAML, see assets/sweeps)")
      ->required()
      ->transform(AssetArgument());
  cmd->add_option("--jobs,-j", options->jobs, "Episodes run in parallel (one thread each)")
      ->check(WholeNumberIn("--jobs", 1, 1024))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Output folder; run the same command again to resume")
      ->capture_default_str();
  cmd->add_option("--shard", options->shard,
                  "K/N: run the episodes with index mod N == K (K from 0); default from "
                  "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set");
  cmd->add_flag("--traces", options->traces, "Keep every row's trace.csv/events.csv/run.json");
  cmd->add_flag("--full-frames", options->full_frames,
                "Render whole frames while a camera tracks the object, not the window perception "
                "reads (windows off): the same rows, to compare against");
  cmd->add_option("--wall-limit", options->wall_limit_s,
                  "Wall-time limit per episode in seconds: past it the row fails")
      ->check(NumberIn("--wall-limit", 1e-6, 1e7, "s"));
  cmd->callback([options, &context] {
    const SweepSpec spec = LoadSweepSpec(options->spec);
    SweepOptions run;
    run.jobs = options->jobs;
    run.out = options->out;
    std::tie(run.shard_index, run.shard_count) = ResolveShard(options->shard);
    run.traces = options->traces;
    run.full_frames = options->full_frames;
    run.wall_limit_s = options->wall_limit_s;
    run.progress = &context.err;
    // a bar only when the progress goes to the process's own stderr and that is a terminal
    run.progress_terminal = &context.err == &std::cerr && ::isatty(STDERR_FILENO);
    // temporary files a killed run left (SIGKILL, a lost node) are not results
    RemoveStaleTemporaryFiles(run.out);
    const auto start = std::chrono::steady_clock::now();
    const SweepReport r = RunSweep(spec, run);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char line[256];
    std::snprintf(line, sizeof(line),
                  "kitchensim sweep: %s, shard %d/%d: %zu rows (%zu resumed, %zu run) in %.1f s "
                  "wall, %zu completed\n",
                  spec.name.c_str(), run.shard_index, run.shard_count, r.rows_total, r.rows_resumed,
                  r.rows_run, wall_s, r.successes);
    context.out << line;
    context.out << "  wrote " << (run.out / "episodes.csv").string() << ", "
                << (run.out / "aggregate.csv").string() << ", " << (run.out / "sweep.json").string()
                << "\n";
  });
}

}  // namespace kitchensim::cli
