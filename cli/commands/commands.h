#pragma once

#include <CLI/CLI.hpp>
#include <ostream>

namespace kitchensim::cli {

/// What every command needs from the program around it.
struct CommandContext {
  std::ostream& out;
  std::ostream& err;
  int exit_code = 0;  ///< a command sets this when it finishes without throwing but fails
};

/// Registers every subcommand on `app`. Commands are registered here and nowhere else.
void AddAllCommands(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
