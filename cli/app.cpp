#include "cli/app.h"

#include <CLI/CLI.hpp>
#include <exception>

#include "cli/commands/commands.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "common/version.h"

namespace kitchensim::cli {

int RunCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"kitchensim: a kitchen robot simulator for dynamic decision making", "kitchensim"};
  app.set_version_flag("--version", std::string("kitchensim ") + kVersion);
  app.require_subcommand(0, 1);
  // set before the commands are added: each inherits it, so every --help ends with it
  app.footer(
      "Exit codes: 0 the command did its job (for listen, render and export whatever the\n"
      "task's outcome); 3 run or replay completed an episode whose task failed (all its files\n"
      "written); 2 invalid input or usage, or an output that cannot be written (the message\n"
      "names the file, the line and key where known, and the reason); 1 an internal error of\n"
      "kitchensim only.");
  CommandContext context{out, err};
  AddAllCommands(app, context);

  // CLI11 wants argv order without the program name, reversed.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  if (!reversed.empty()) reversed.pop_back();
  try {
    app.parse(reversed);
    if (app.get_subcommands().empty()) {
      out << app.help();
    }
    return context.exit_code;
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive here as "successes" with exit code 0
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {
    err << PrintableMessage(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "kitchensim: internal error: " << PrintableMessage(e.what()) << "\n";
    return 1;
  }
}

}  // namespace kitchensim::cli
