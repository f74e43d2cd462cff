#include "cli/sweep/episode_table.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/csv.h"
#include "common/input_error.h"
#include "common/message_text.h"

namespace kitchensim::cli {
namespace {

std::string NoNewlines(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

// NaN (not measured) as an empty cell
std::string FormatOptional(double value) { return FormatOptionalDouble(value); }

// a task's count, empty for a scenario without a task (where it does not exist)
std::string TaskCount(const EpisodeSummary& s, int count) {
  return s.has_task ? std::to_string(count) : "";
}

}  // namespace

const std::vector<SummaryColumn>& EpisodeSummaryColumns() {
  static const std::vector<SummaryColumn> kColumns = {
      {"outcome", [](const EpisodeSummary& s) { return s.outcome; }},
      {"failure_reason", [](const EpisodeSummary& s) { return NoNewlines(s.failure_reason); }},
      {"sim_time_s", [](const EpisodeSummary& s) { return FormatDouble(s.sim_time_s); }},
      {"physics_steps", [](const EpisodeSummary& s) { return std::to_string(s.physics_steps); }},
      {"control_ticks", [](const EpisodeSummary& s) { return std::to_string(s.control_ticks); }},
      {"impacts", [](const EpisodeSummary& s) { return std::to_string(s.impacts); }},
      {"disturbances", [](const EpisodeSummary& s) { return std::to_string(s.disturbances); }},
      // the task's figures, empty for scenarios without a task
      {"task_time_s", [](const EpisodeSummary& s) { return FormatOptional(s.task_time_s); }},
      {"transitions", [](const EpisodeSummary& s) { return TaskCount(s, s.transitions); }},
      {"switches", [](const EpisodeSummary& s) { return TaskCount(s, s.switches); }},
      {"corrections", [](const EpisodeSummary& s) { return TaskCount(s, s.corrections); }},
      {"collisions", [](const EpisodeSummary& s) { return TaskCount(s, s.collisions); }},
      {kPlaceErrorColumn, [](const EpisodeSummary& s) { return FormatOptional(s.place_error_m); }},
      // the scenario's own random draws (name=value;...), one column whatever their number
      {"scenario_draws",
       [](const EpisodeSummary& s) {
         std::string text;
         for (const auto& [name, value] : s.sampled) {
           text += (text.empty() ? "" : ";") + name + "=" + FormatDouble(value);
         }
         return text;
       }},
      // the same hash as the episode's run.json: a row and its replay name one configuration
      {"configuration_hash", [](const EpisodeSummary& s) { return s.configuration_hash; }},
  };
  return kColumns;
}

std::vector<std::string> EpisodeHeader(const SweepSpec& spec) {
  std::vector<std::string> header = {"index", "policy", "seed"};
  for (const SweepParameter& p : spec.parameters) header.push_back(p.path);
  for (const SummaryColumn& c : EpisodeSummaryColumns()) header.push_back(c.name);
  return header;
}

std::string EpisodeRow(const EpisodeDraw& draw, const std::string& policy,
                       const EpisodeSummary& summary) {
  std::vector<std::string> fields = {std::to_string(draw.index), policy, std::to_string(draw.seed)};
  for (const std::string& v : draw.values) fields.push_back(NoNewlines(v));
  for (const SummaryColumn& c : EpisodeSummaryColumns()) fields.push_back(c.format(summary));
  return CsvRow(fields);
}

std::optional<EpisodeRecord> ParseEpisodeRow(const std::string& line, const SweepSpec& spec) {
  if (line.empty() || line.back() != '\n') return std::nullopt;
  EpisodeRecord r;
  r.line = line;
  r.fields = SplitCsvRow(std::string_view(line).substr(0, line.size() - 1));
  if (r.fields.size() != EpisodeHeader(spec).size()) return std::nullopt;
  try {
    std::size_t used = 0;
    r.index = std::stoll(r.fields[0], &used);
    if (used != r.fields[0].size() || r.index < 0 || r.index >= spec.episodes) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  r.policy = r.fields[1];
  if (std::find(spec.policies.begin(), spec.policies.end(), r.policy) == spec.policies.end()) {
    return std::nullopt;
  }
  return r;
}

namespace {

// Why a row does not fit the sweep's columns (ParseEpisodeRow said it does not).
std::string RowProblem(const std::string& line, const SweepSpec& spec) {
  if (line.empty() || line.back() != '\n') return "the row has no end of line";
  const std::vector<std::string> fields =
      SplitCsvRow(std::string_view(line).substr(0, line.size() - 1));
  const std::size_t expected = EpisodeHeader(spec).size();
  if (fields.size() != expected) {
    return "expected " + std::to_string(expected) + " fields (this sweep's columns), found " +
           std::to_string(fields.size());
  }
  if (std::find(spec.policies.begin(), spec.policies.end(), fields[1]) == spec.policies.end()) {
    return "expected one of this sweep's policies in the second field, found " +
           QuoteInput(fields[1]);
  }
  return "expected an episode index in [0, " + std::to_string(spec.episodes - 1) +
         "] in the first field, found " + QuoteInput(fields[0]);
}

}  // namespace

std::vector<EpisodeRecord> ParseEpisodeRows(const SweepSpec& spec,
                                            const std::vector<std::string>& lines,
                                            const std::string& file, int first_line) {
  std::vector<EpisodeRecord> rows;
  std::set<std::pair<std::int64_t, std::string>> seen;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto r = ParseEpisodeRow(lines[i], spec);
    if (!r) {
      throw InputError(file, first_line + static_cast<int>(i), "",
                       "a row that does not fit this sweep: " + RowProblem(lines[i], spec));
    }
    if (seen.insert({r->index, r->policy}).second) rows.push_back(std::move(*r));
  }
  return rows;
}

std::string EpisodesCsv(const SweepSpec& spec, std::vector<EpisodeRecord> rows) {
  auto rank = [&spec](const std::string& policy) {
    return std::find(spec.policies.begin(), spec.policies.end(), policy) - spec.policies.begin();
  };
  std::sort(rows.begin(), rows.end(), [&rank](const EpisodeRecord& a, const EpisodeRecord& b) {
    if (a.index != b.index) return a.index < b.index;
    return rank(a.policy) < rank(b.policy);
  });
  std::string text = CsvRow(EpisodeHeader(spec));
  for (const EpisodeRecord& r : rows) text += r.line;
  return text;
}

}  // namespace kitchensim::cli
