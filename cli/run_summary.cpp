#include "cli/run_summary.h"

#include "cli/sweep/episode_table.h"
#include "common/atomic_file.h"
#include "common/csv.h"

namespace kitchensim::cli {

std::string RunSummaryCsv(const EpisodeSummary& summary) {
  std::vector<std::string> header = {"index", "policy", "seed"};
  std::vector<std::string> row = {"", summary.policy, std::to_string(summary.seed)};
  for (const SummaryColumn& c : EpisodeSummaryColumns()) {
    header.push_back(c.name);
    row.push_back(c.format(summary));
  }
  return CsvRow(header) + CsvRow(row);
}

void WriteRunSummary(const std::filesystem::path& path, const EpisodeSummary& summary) {
  WriteFileAtomically(path, RunSummaryCsv(summary));
}

}  // namespace kitchensim::cli
