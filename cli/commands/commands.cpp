#include "cli/commands/commands.h"

namespace kitchensim::cli {

void AddAllCommands(CLI::App& app, CommandContext& context) {
  (void)app;
  (void)context;
}

}  // namespace kitchensim::cli
