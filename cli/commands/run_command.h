#pragma once

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim run [SCENARIO] [--seed N] [--duration S] [--out DIR]`: one episode.
void AddRunCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
