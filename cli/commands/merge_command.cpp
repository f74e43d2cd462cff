#include "cli/commands/merge_command.h"

#include <memory>

#include "cli/sweep/sweep_runner.h"

namespace kitchensim::cli {
namespace {

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
};

}  // namespace

void AddMergeCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the shard folders of a sweep into one episodes.csv and aggregate.csv");
  cmd->add_option("dirs", options->dirs, "Shard output folders of one sweep")->required();
  cmd->add_option("--out", options->out, "Folder for the merged sweep")->required();
  cmd->callback([options, &context] {
    std::vector<std::filesystem::path> dirs(options->dirs.begin(), options->dirs.end());
    const std::size_t rows = MergeSweeps(dirs, options->out);
    context.out << "kitchensim merge: " << dirs.size() << " folders, " << rows << " rows -> "
                << options->out << "\n";
  });
}

}  // namespace kitchensim::cli
