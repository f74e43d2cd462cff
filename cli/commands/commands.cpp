#include "cli/commands/commands.h"

#include "cli/commands/export_command.h"
#include "cli/commands/fuzzy_command.h"
#include "cli/commands/net_command.h"
#include "cli/commands/run_command.h"
#include "cli/commands/scene_command.h"

namespace kitchensim::cli {

void AddAllCommands(CLI::App& app, CommandContext& context) {
  AddRunCommand(app, context);
  AddSceneCommand(app, context);
  AddExportCommand(app, context);
  AddFuzzyCommand(app, context);
  AddNetCommand(app, context);
}

}  // namespace kitchensim::cli
