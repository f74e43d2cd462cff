#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/scenario.h"

namespace kitchensim::cli {

/// What an episode writes, and where.
struct EpisodeOutputs {
  std::filesystem::path dir;  ///< empty: write nothing
  bool trace = true;          ///< trace.csv
  bool events = true;         ///< events.csv
  bool run_json = true;       ///< run.json
};

/// One episode's overrides of the scenario.
struct EpisodeOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
};

/// What came of an episode: one summary row.
struct EpisodeSummary {
  std::uint64_t seed = 0;
  std::string outcome;         ///< completed | failed
  std::string failure_reason;  ///< empty on success
  double sim_time_s = 0.0;
  long physics_steps = 0;
  long control_ticks = 0;
  std::size_t impacts = 0;
  std::size_t disturbances = 0;
  std::vector<std::pair<std::string, double>> sampled;  ///< every random draw of the scenario
};

/// Runs one episode of a scenario: owns the loop and its time (see DESIGN.md "One control
/// tick"). The scenario and its scene are shared read-only; everything that changes lives in
/// the episode.
EpisodeSummary RunEpisode(const Scenario& scenario, const EpisodeOverrides& overrides,
                          const EpisodeOutputs& outputs);

}  // namespace kitchensim::cli
