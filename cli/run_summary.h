#pragma once

#include <filesystem>
#include <string>

#include "cli/episode.h"

namespace kitchensim::cli {

/// The exit code of `run` and `replay` when the episode ran to its end but failed (its task,
/// a collision, a diverged physics step): every output is written, and scripts can tell this
/// from invalid input (2) and from kitchensim's own faults (1).
inline constexpr int kTaskFailedExitCode = 3;

/// summary.csv of one run: a header and one row with the columns of a sweep's episodes.csv
/// (index, policy, seed, then EpisodeSummaryColumns), so that runs and sweep rows concatenate.
/// A run is no sweep row: its index is empty, and it has no sweep-parameter columns.
std::string RunSummaryCsv(const EpisodeSummary& summary);

/// Writes RunSummaryCsv through an AtomicFile. @throws OutputError.
void WriteRunSummary(const std::filesystem::path& path, const EpisodeSummary& summary);

}  // namespace kitchensim::cli
