#include "cli/commands/vocabulary_command.h"

#include "control/task/vocabulary.h"

namespace kitchensim::cli {

void AddVocabularyCommand(CLI::App& app, CommandContext& context) {
  CLI::App* command = app.add_subcommand(
      "vocabulary",
      "List what task files can name: the controllers of skills' hybrid motions, the conditions "
      "of leave conditions and guards, the effects of transitions and the events, each with its "
      "parameters (kind, unit, range, default)");
  command->callback(
      [&context]() { context.out << control::DescribeVocabulary(control::StandardVocabulary()); });
}

}  // namespace kitchensim::cli
