#pragma once

#include <string>

#include "cli/episode.h"
#include "cli/scenario.h"

namespace kitchensim::cli {

/// run.json: the program version, the resolved configuration (every setting in force, every
/// random draw) and the seed: everything needed to replay the episode exactly.
std::string RunManifest(const Scenario& scenario, const EpisodeSummary& summary, double duration_s);

}  // namespace kitchensim::cli
