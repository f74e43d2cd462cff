#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>

#include "cli/sweep/sweep_spec.h"

namespace kitchensim::cli {

/// How to run a sweep.
struct SweepOptions {
  int jobs = 1;  ///< worker threads, each running one episode (one world) at a time
  std::filesystem::path out;
  int shard_index = 0;  ///< 0-based: this run takes the episodes with index mod count == index
  int shard_count = 1;
  bool traces = false;       ///< keep trace.csv, events.csv, run.json per row in out/traces/
  bool full_frames = false;  ///< EpisodeOverrides::full_frames (windows off)
  std::optional<double> wall_limit_s;  ///< per episode (and policy)
  std::ostream* progress = nullptr;    ///< where the progress goes (nullptr: silent)
  bool progress_terminal = false;      ///< redraw a bar in place
  /// Test hook that stands in for a kill: stop after this many new rows, leaving the journal as
  /// it is and writing neither episodes.csv nor aggregate.csv.
  std::optional<std::size_t> stop_after_rows;
};

/// What a run of RunSweep did.
struct SweepReport {
  std::size_t rows_total = 0;    ///< rows of this shard
  std::size_t rows_resumed = 0;  ///< found finished in the journal
  std::size_t rows_run = 0;
  std::size_t successes = 0;  ///< of this shard's rows, resumed ones included
  bool finished = false;      ///< episodes.csv and aggregate.csv written
};

/// Runs (or resumes) a sweep into options.out:
///   sweep.json   the spec, version, seeds (see SweepManifest); must match when resuming
///   journal.csv  finished rows in completion order, appended crash-safely (EpisodeJournal)
///   episodes.csv the rows of this shard sorted by (index, policy), written atomically at the end
///   aggregate.csv statistics of those rows (AggregateCsv), written atomically at the end
/// An episode that throws, ends with a non-finite result or passes the wall limit is a failed
/// row with its reason; the sweep goes on.
/// @throws InputError for a bad spec value range, an --out folder of another sweep.
SweepReport RunSweep(const SweepSpec& spec, const SweepOptions& options);

/// Combines the folders of a sweep's shards (or partial runs) into `out`: the same sweep.json,
/// episodes.csv and aggregate.csv as one run of the whole sweep gives.
/// @throws InputError when the folders hold different sweeps, disagree on a row, or lack rows.
std::size_t MergeSweeps(const std::vector<std::filesystem::path>& dirs,
                        const std::filesystem::path& out);

/// The episodes.csv row that the sweep in `dir` has for (index, policy), from episodes.csv or,
/// for an unfinished sweep, from journal.csv; empty when absent.
std::string FindSweepRow(const SweepSpec& spec, const std::filesystem::path& dir,
                         std::int64_t index, const std::string& policy);

}  // namespace kitchensim::cli
