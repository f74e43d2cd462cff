#include "cli/commands/commands.h"

#include "cli/commands/export_command.h"
#include "cli/commands/fuzzy_command.h"
#include "cli/commands/listen_command.h"
#include "cli/commands/localize_command.h"
#include "cli/commands/locate_command.h"
#include "cli/commands/merge_command.h"
#include "cli/commands/net_command.h"
#include "cli/commands/render_command.h"
#include "cli/commands/replay_command.h"
#include "cli/commands/robot_command.h"
#include "cli/commands/run_command.h"
#include "cli/commands/scene_command.h"
#include "cli/commands/sweep_command.h"
#include "cli/commands/vocabulary_command.h"

namespace kitchensim::cli {

void AddAllCommands(CLI::App& app, CommandContext& context) {
  AddRunCommand(app, context);
  AddSceneCommand(app, context);
  AddExportCommand(app, context);
  AddFuzzyCommand(app, context);
  AddNetCommand(app, context);
  AddLocateCommand(app, context);
  AddRobotCommand(app, context);
  AddRenderCommand(app, context);
  AddLocalizeCommand(app, context);
  AddListenCommand(app, context);
  AddSweepCommand(app, context);
  AddMergeCommand(app, context);
  AddReplayCommand(app, context);
  AddVocabularyCommand(app, context);
}

}  // namespace kitchensim::cli
