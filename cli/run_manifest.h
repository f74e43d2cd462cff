#pragma once

#include <string>

#include "cli/episode.h"
#include "cli/resolved_configuration.h"
#include "cli/scenario.h"

namespace kitchensim::cli {

/// What identifies an episode that has run: its seed, resolved policy, duration and draws.
EpisodeIdentity IdentityOf(const EpisodeSummary& summary, double duration_s);

/// run.json: the program (version and the git commit it was built from), the scenario file
/// (absolute, for `render` and `export` of the run folder), the seed and policy, the complete
/// resolved configuration with a content hash of every input file (WriteResolvedConfiguration)
/// and its hash (`configuration_hash`, the same as the episode's row in a sweep), every random
/// draw, and the result. Two runs with the same configuration_hash ran the same experiment.
std::string RunManifest(const Scenario& scenario, const EpisodeSummary& summary, double duration_s);

}  // namespace kitchensim::cli
