#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim merge DIR... --out DIR`: combines the shards of a sweep (see MergeSweeps).
void AddMergeCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
