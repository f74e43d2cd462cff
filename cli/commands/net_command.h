#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim net TASK.yaml [--format text|dot|pnml] [--out FILE]`: loads and validates a
/// Petri-net task and prints it as text (with its conflicts and dead ends), as Graphviz DOT or
/// as PNML (conflicts and dead ends as comments). An arc to an unknown place, a transition
/// without input, an unreachable goal or any other malformed field is an input error (exit
/// code 2).
void AddNetCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
