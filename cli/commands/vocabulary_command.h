#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim vocabulary`: every controller, condition, effect and event a task file can name,
/// with its parameters (kinds, units, ranges, defaults).
void AddVocabularyCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
