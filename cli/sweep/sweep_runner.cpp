#include "cli/sweep/sweep_runner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "cli/episode.h"
#include "cli/sweep/aggregate.h"
#include "cli/sweep/episode_draw.h"
#include "cli/sweep/episode_journal.h"
#include "cli/sweep/episode_table.h"
#include "cli/sweep/sweep_lock.h"
#include "cli/sweep/sweep_manifest.h"
#include "cli/sweep/sweep_progress.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"

namespace kitchensim::cli {
namespace {

using RowKey = std::pair<std::int64_t, std::string>;

EpisodeSummary FailedSummary(std::uint64_t seed, std::string reason) {
  EpisodeSummary s;
  s.seed = seed;
  s.outcome = "failed";
  s.failure_reason = std::move(reason);
  return s;
}

// Runs one (episode, policy) and never throws for what the episode does.
EpisodeSummary RunOne(const Scenario& scenario, const EpisodeDraw& draw, const std::string& policy,
                      const SweepOptions& options, const std::atomic<bool>& cancel) {
  EpisodeOverrides overrides;
  overrides.seed = draw.seed;
  overrides.policy = policy;
  overrides.cancel = &cancel;
  overrides.full_frames = options.full_frames;
  if (options.wall_limit_s) {
    overrides.deadline = std::chrono::steady_clock::now() +
                         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(*options.wall_limit_s));
  }
  EpisodeOutputs outputs;
  if (options.traces) {
    outputs.dir = options.out / "traces" / ("episode_" + std::to_string(draw.index) + "_" + policy);
    CreateOutputFolder(outputs.dir);
  }
  try {
    EpisodeSummary s = RunEpisode(scenario, overrides, outputs);
    if (!std::isfinite(s.sim_time_s)) {
      return FailedSummary(draw.seed, "non-finite result: sim_time_s");
    }
    for (const auto& [name, value] : s.sampled) {
      if (!std::isfinite(value)) return FailedSummary(draw.seed, "non-finite draw: " + name);
    }
    return s;
  } catch (const InputError& e) {
    return FailedSummary(draw.seed, std::string("invalid scenario: ") + e.what());
  } catch (const std::exception& e) {
    return FailedSummary(draw.seed, std::string("exception: ") + e.what());
  }
}

bool InShard(std::int64_t index, const SweepOptions& o) {
  return index % o.shard_count == o.shard_index;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;
    lines.push_back(text.substr(start, end + 1 - start));
    start = end + 1;
  }
  return lines;
}

void WriteResults(const SweepSpec& spec, const std::filesystem::path& out,
                  const std::vector<EpisodeRecord>& rows) {
  WriteFileAtomically(out / "episodes.csv", EpisodesCsv(spec, rows));
  WriteFileAtomically(out / "aggregate.csv", AggregateCsv(spec, rows));
}

// sweep.json: written once; a resumed run must be the same sweep
void WriteOrCheckManifest(const SweepSpec& spec, const std::filesystem::path& out) {
  const std::string manifest = SweepManifest(spec);
  const std::filesystem::path manifest_file = out / "sweep.json";
  if (std::filesystem::exists(manifest_file)) {
    if (ReadFile(manifest_file) != manifest) {
      throw InputError(manifest_file.string(), 0, "",
                       "this folder holds another sweep (or one from another version): use "
                       "another --out folder or remove it");
    }
  } else {
    WriteFileAtomically(manifest_file, manifest);
  }
}

// The rows of this shard that the journal already holds, counted into the report.
std::vector<EpisodeRecord> ResumedRows(const SweepSpec& spec, const SweepOptions& options,
                                       const EpisodeJournal& journal, SweepReport& report) {
  std::vector<EpisodeRecord> rows;
  // the journal's line 1 is its header
  for (EpisodeRecord& r :
       ParseEpisodeRows(spec, journal.recovered_lines(), journal.path().string(), 2)) {
    if (InShard(r.index, options)) rows.push_back(std::move(r));
  }
  const std::size_t outcome = EpisodeHeader(spec).size() - EpisodeSummaryColumns().size();
  for (const EpisodeRecord& r : rows) report.successes += r.fields[outcome] == kSuccessOutcome;
  report.rows_resumed = rows.size();
  return rows;
}

// The episodes of this shard with a policy still to run; counts the shard's rows.
std::vector<std::int64_t> PendingEpisodes(const SweepSpec& spec, const SweepOptions& options,
                                          const std::set<RowKey>& done, SweepReport& report) {
  std::vector<std::int64_t> pending;
  for (std::int64_t k = options.shard_index; k < spec.episodes; k += options.shard_count) {
    report.rows_total += spec.policies.size();
    for (const std::string& p : spec.policies) {
      if (!done.count({k, p})) {
        pending.push_back(k);
        break;
      }
    }
  }
  return pending;
}

// --shard K/N: this shard runs episodes K, K + N, ...
void CheckShard(const SweepOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw InputError("<command line>", 0, "--shard",
                     "expected K/N with 0 <= K < N, found " + std::to_string(options.shard_index) +
                         "/" + std::to_string(options.shard_count));
  }
}

// An episode's scenario with its draws, or why its draws make no valid scenario (the episode
// then fails with that reason and the sweep goes on).
std::optional<Scenario> InstantiateEpisode(const ScenarioTemplate& scenario_template,
                                           const SweepSpec& spec, const EpisodeDraw& draw,
                                           sim::MeshCache& meshes, std::string* invalid) {
  try {
    return scenario_template.Instantiate(spec, draw.values, meshes);
  } catch (const InputError& e) {
    *invalid = std::string("invalid scenario: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace

SweepReport RunSweep(const SweepSpec& spec, const SweepOptions& options) {
  CheckShard(options);
  // the base scenario, loaded once; its scene is shared read-only by every episode
  sim::MeshCache meshes;
  const ScenarioTemplate scenario_template(spec.scenario, meshes);
  scenario_template.CheckRanges(spec, meshes);

  CreateOutputFolder(options.out);
  // one sweep at a time per folder, held until the sweep returns
  const SweepLock lock(options.out);
  if (lock.taken_over_from() && options.progress) {
    *options.progress << "kitchensim sweep: took over the lock of " << *lock.taken_over_from()
                      << ", which ended without releasing it\n";
  }
  WriteOrCheckManifest(spec, options.out);

  EpisodeJournal journal(options.out / "journal.csv", CsvRow(EpisodeHeader(spec)));
  SweepReport report;
  std::vector<EpisodeRecord> rows = ResumedRows(spec, options, journal, report);
  std::set<RowKey> done;
  for (const EpisodeRecord& r : rows) done.insert({r.index, r.policy});
  const std::vector<std::int64_t> pending = PendingEpisodes(spec, options, done, report);

  SweepProgress progress(options.progress, options.progress_terminal, report.rows_total,
                         report.rows_resumed);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> rows_run{0};
  std::atomic<std::size_t> successes{0};
  std::atomic<bool> stop{false};
  std::mutex rows_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    try {
      for (std::size_t i = next++; i < pending.size() && !stop; i = next++) {
        const EpisodeDraw draw = DrawEpisode(spec, pending[i]);
        // one scenario per episode, shared by its policies: paired on the same draws
        std::string invalid;
        const std::optional<Scenario> scenario =
            InstantiateEpisode(scenario_template, spec, draw, meshes, &invalid);
        for (const std::string& policy : spec.policies) {
          if (stop) break;
          if (done.count({draw.index, policy})) continue;
          const EpisodeSummary s = scenario ? RunOne(*scenario, draw, policy, options, stop)
                                            : FailedSummary(draw.seed, invalid);
          if (stop && s.failure_reason == "cancelled") break;
          const std::string line = EpisodeRow(draw, policy, s);
          journal.Append(line);
          const bool success = s.outcome == kSuccessOutcome;
          {
            const std::lock_guard<std::mutex> lock(rows_mutex);
            rows.push_back(*ParseEpisodeRow(line, spec));
          }
          if (success) ++successes;
          progress.Add(success);
          const std::size_t n = ++rows_run;
          if (options.stop_after_rows && n >= *options.stop_after_rows) stop = true;
        }
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(rows_mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(pending.size())));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  progress.Finish();

  report.rows_run = rows_run;
  report.successes += successes;
  if (stop && options.stop_after_rows) return report;
  WriteResults(spec, options.out, rows);
  report.finished = true;
  return report;
}

std::size_t MergeSweeps(const std::vector<std::filesystem::path>& dirs,
                        const std::filesystem::path& out) {
  if (dirs.empty()) throw InputError("<command line>", 0, "DIR", "expected at least one folder");
  const std::string manifest = ReadFile(dirs.front() / "sweep.json");
  const SweepSpec spec = ReadSweepManifest(dirs.front());
  std::map<RowKey, EpisodeRecord> rows;
  for (const std::filesystem::path& dir : dirs) {
    if (ReadFile(dir / "sweep.json") != manifest) {
      throw InputError((dir / "sweep.json").string(), 0, "",
                       "another sweep than " + (dirs.front() / "sweep.json").string());
    }
    // a shard that finished has episodes.csv; one that did not still has its journal
    const std::filesystem::path file =
        std::filesystem::exists(dir / "episodes.csv") ? dir / "episodes.csv" : dir / "journal.csv";
    std::vector<std::string> lines = Lines(ReadFile(file));
    if (lines.empty() || lines.front() != CsvRow(EpisodeHeader(spec))) {
      throw InputError(file.string(), 1, "", "expected the header of this sweep's rows");
    }
    lines.erase(lines.begin());
    for (EpisodeRecord& r : ParseEpisodeRows(spec, lines, file.string(), 2)) {
      const RowKey key{r.index, r.policy};
      auto [it, inserted] = rows.emplace(key, r);
      if (!inserted && it->second.line != r.line) {
        throw InputError(file.string(), 0, "",
                         "episode " + std::to_string(r.index) + " policy " + r.policy +
                             " differs from the row of another folder");
      }
    }
  }
  std::size_t missing = 0;
  std::string first_missing;
  for (std::int64_t k = 0; k < spec.episodes; ++k) {
    for (const std::string& p : spec.policies) {
      if (!rows.count({k, p})) {
        if (missing++ == 0) first_missing = std::to_string(k) + " (" + p + ")";
      }
    }
  }
  if (missing > 0) {
    throw InputError("<command line>", 0, "DIR",
                     std::to_string(missing) + " rows are missing from these folders, the first " +
                         "episode " + first_missing + ": is a shard missing or unfinished?");
  }
  std::vector<EpisodeRecord> all;
  for (auto& [key, r] : rows) all.push_back(std::move(r));
  CreateOutputFolder(out);
  WriteFileAtomically(out / "sweep.json", manifest);
  WriteResults(spec, out, all);
  return all.size();
}

std::string FindSweepRow(const SweepSpec& spec, const std::filesystem::path& dir,
                         std::int64_t index, const std::string& policy) {
  for (const char* name : {"episodes.csv", "journal.csv"}) {
    if (!std::filesystem::exists(dir / name)) continue;
    for (const std::string& line : Lines(ReadFile(dir / name))) {
      const auto r = ParseEpisodeRow(line, spec);
      if (r && r->index == index && r->policy == policy) return line;
    }
  }
  return {};
}

}  // namespace kitchensim::cli
