#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/episode.h"
#include "cli/sweep/episode_draw.h"
#include "cli/sweep/sweep_spec.h"

namespace kitchensim::cli {

/// episodes.csv: one row per (episode, policy). Columns: index, policy, seed, one per sweep
/// parameter (named by its path), then the summary columns of EpisodeSummaryColumns().
/// The case study adds its counts (switches, corrections, collisions, estimate errors) as
/// further summary columns; nothing else changes.
struct SummaryColumn {
  const char* name;
  std::string (*format)(const EpisodeSummary& summary);
};
const std::vector<SummaryColumn>& EpisodeSummaryColumns();

/// Name of the summary column that says whether an episode succeeded, its success value, and
/// the time column whose median aggregate.csv reports.
inline constexpr const char* kOutcomeColumn = "outcome";
inline constexpr const char* kSuccessOutcome = "completed";
inline constexpr const char* kTimeColumn = "sim_time_s";
inline constexpr const char* kPlaceErrorColumn = "place_error_m";

/// The header fields of episodes.csv for a sweep.
std::vector<std::string> EpisodeHeader(const SweepSpec& spec);

/// One row, ending in a newline, with no newline inside (a journal line).
std::string EpisodeRow(const EpisodeDraw& draw, const std::string& policy,
                       const EpisodeSummary& summary);

/// A parsed row of episodes.csv.
struct EpisodeRecord {
  std::int64_t index = 0;
  std::string policy;
  std::vector<std::string> fields;  ///< every field, header order
  std::string line;                 ///< the row as written, with its newline
};

/// Parses a row; nothing when it does not fit the header (field count, index, policy).
std::optional<EpisodeRecord> ParseEpisodeRow(const std::string& line, const SweepSpec& spec);

/// Parses the rows of a journal.csv or episodes.csv (after its header); a second row for the
/// same (index, policy) is dropped (a resumed sweep may have written one twice).
/// @param first_line the 1-based line of lines[0] in `file`, for messages.
/// @throws InputError `file:line: ...` naming the first row that does not fit and why.
std::vector<EpisodeRecord> ParseEpisodeRows(const SweepSpec& spec,
                                            const std::vector<std::string>& lines,
                                            const std::string& file, int first_line);

/// episodes.csv: the header, then the rows sorted by index and then by the policy's position
/// in spec.policies.
std::string EpisodesCsv(const SweepSpec& spec, std::vector<EpisodeRecord> rows);

}  // namespace kitchensim::cli
