#include "cli/commands/net_command.h"

#include <memory>
#include <string>

#include "cli/asset_argument.h"
#include "cli/output_format.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "control/petri/net_export.h"
#include "control/petri/net_loader.h"
#include "control/task/task_definition.h"

namespace kitchensim::cli {
namespace {

struct NetOptions {
  std::string task;
  std::string format = "text";
  std::string out;
};

// The analysis as one line per finding, for the comment block of the DOT and PNML outputs.
std::vector<std::string> Findings(const control::petri::PetriNet& net) {
  std::vector<std::string> lines;
  for (int p : net.StructuralConflicts()) {
    std::string line = "conflict at " + net.places()[p].name + ":";
    for (const auto& e : net.successors()[p]) line += " " + net.transitions()[e.transition].name;
    lines.push_back(line);
  }
  for (int p : net.DeadEnds()) {
    lines.push_back("dead end: " + net.places()[p].name + " (goal unreachable)");
  }
  if (lines.empty()) lines.push_back("no conflicts, no dead ends");
  // loading checked that the marking is not empty and reaches every goal
  std::string marking = "initial marking:";
  const control::petri::Marking m = net.InitialMarking();
  for (std::size_t p = 0; p < m.size(); ++p) {
    if (m[p] > 0) marking += " " + net.places()[p].name + "(" + std::to_string(m[p]) + ")";
  }
  lines.push_back(marking + "; every goal reachable from it");
  return lines;
}

void Run(const NetOptions& options, CommandContext& context) {
  if (!options.out.empty()) {
    if (options.format == "text") CheckOutputExtension(options.out, "--out", {".txt"}, "text");
    if (options.format == "dot") CheckOutputExtension(options.out, "--out", {".dot", ".gv"}, "DOT");
    if (options.format == "pnml") {
      CheckOutputExtension(options.out, "--out", {".pnml", ".xml"}, "PNML");
    }
  }
  // a task file (a net with skills) is checked whole: skills, resources, every vocabulary name
  const YamlNode root = YamlNode::LoadFile(options.task);
  std::shared_ptr<const control::TaskDefinition> task;
  if (root.IsMap() && root.Has("skills")) {
    task = control::TaskDefinition::Load(options.task, control::StandardVocabulary());
  }
  const control::petri::PetriNet net = task ? task->net() : control::petri::LoadNet(root);
  std::string text;
  if (options.format == "text") {
    text = control::petri::FormatNetText(net);
  } else if (options.format == "dot") {
    for (const std::string& line : Findings(net)) text += "// " + line + "\n";
    text += control::petri::FormatNetDot(net, net.InitialMarking());
  } else {
    text = control::petri::FormatNetPnml(net);
    // an XML comment may not precede the declaration, so it follows it
    const std::size_t declaration_end = text.find("?>\n") + 3;
    std::string comments;
    for (const std::string& line : Findings(net)) comments += "<!-- " + line + " -->\n";
    text.insert(declaration_end, comments);
  }
  if (options.out.empty()) {
    context.out << text;
  } else {
    WriteFileAtomically(options.out, text);
  }
}

}  // namespace

void AddNetCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<NetOptions>();
  CLI::App* command = app.add_subcommand(
      "net",
      "Validate a Petri-net task (a task file whole: its skills, resources and every vocabulary\n"
      "name) and print it with its conflicts and dead ends. Exit codes: 0 printed, 2 invalid\n"
      "input or an unwritable output, 1 internal error.");
  command->add_option("task", options->task, "the task net (YAML)")
      ->required()
      ->transform(AssetArgument());
  command->add_option("--format", options->format, "text, dot (Graphviz) or pnml (ISO/IEC 15909-2)")
      ->check(CLI::IsMember({"text", "dot", "pnml"}))
      ->capture_default_str();
  command->add_option("--out", options->out,
                      "write here (atomically; .txt, .dot or .gv, .pnml or .xml as --format says) "
                      "instead of standard output");
  command->callback([options, &context]() { Run(*options, context); });
}

}  // namespace kitchensim::cli
