// A sweep's journal.csv as a resumed sweep, `merge` and `replay` read it: recovered by the
// journal, parsed into rows, sorted into episodes.csv and aggregated, for the default policy
// comparison's columns.

#include "cli/sweep/aggregate.h"
#include "cli/sweep/episode_journal.h"
#include "cli/sweep/episode_table.h"
#include "cli/sweep/sweep_spec.h"
#include "common/csv.h"
#include "fuzz/fuzz_support.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const cli::SweepSpec spec = cli::ParseSweepSpec(
      "scenario: ../scenarios/default.yaml\nepisodes: 4\npolicies: [global, local]\n"
      "parameters:\n  duration_s: {uniform: [1, 2]}\n  disturbances[0].drop.time: {grid: [1, 2]}\n",
      fuzz::WorkDir() / "input" / "sweep.yaml");
  const auto path = fuzz::WriteInput("journal.csv", fuzz::AsText(data, size));
  fuzz::ExpectOnlyInputErrors([&] {
    const cli::EpisodeJournal journal(path, CsvRow(cli::EpisodeHeader(spec)));
    const auto rows = cli::ParseEpisodeRows(spec, journal.recovered_lines(), path.string(), 2);
    cli::EpisodesCsv(spec, rows);
    cli::AggregateCsv(spec, rows);
  });
  return 0;
}
