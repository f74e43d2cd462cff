#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim replay DIR --episode K [--policy P] --out RUN_DIR`: runs one row of a sweep again
/// with full outputs and checks that its summary row is byte-identical to the sweep's.
void AddReplayCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
