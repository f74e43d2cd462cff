#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim sweep SPEC --jobs N --out DIR [--shard K/N] [--traces] [--wall-limit S]`: runs or
/// resumes a Monte-Carlo sweep (see RunSweep).
void AddSweepCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
