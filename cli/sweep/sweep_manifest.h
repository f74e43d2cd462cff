#pragma once

#include <filesystem>
#include <string>

#include "cli/sweep/sweep_spec.h"

namespace kitchensim::cli {

/// DIR/sweep.json: program version, the sweep file's path and text, the base scenario, the sweep
/// seed and every episode's seed. It holds nothing about threads or shards, so every shard of a
/// sweep writes the same bytes and merge checks that they agree.
std::string SweepManifest(const SweepSpec& spec);

/// The spec of the sweep in `dir`, parsed again from the text kept in its sweep.json (JSON is
/// read as YAML). @throws InputError when sweep.json is missing or unreadable.
SweepSpec ReadSweepManifest(const std::filesystem::path& dir);

}  // namespace kitchensim::cli
