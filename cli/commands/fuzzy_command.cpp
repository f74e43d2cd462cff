#include "cli/commands/fuzzy_command.h"

#include <charconv>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/asset_argument.h"
#include "cli/output_format.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"
#include "control/fuzzy/rule_base.h"

namespace kitchensim::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";

struct FuzzyOptions {
  std::string rules;
  std::vector<std::string> sets;
  std::string table;
  std::string out;
};

double ParseNumber(const std::string& text, const std::string& option, const std::string& whole) {
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw InputError(kCommandLine, 0, option,
                     "expected a finite number, found '" + text + "' in '" + whole + "'");
  }
  return value;
}

// NAME=VALUE
std::pair<std::string, std::string> SplitAssignment(const std::string& text,
                                                    const std::string& option,
                                                    const std::string& expected) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(kCommandLine, 0, option, "expected " + expected + ", found '" + text + "'");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

void CheckInputName(const control::fuzzy::RuleBase& rules, const std::string& name,
                    const std::string& option) {
  if (rules.InputIndex(name) >= 0) return;
  std::string names;
  for (const auto& v : rules.inputs()) names += (names.empty() ? "" : ", ") + v.name;
  throw InputError(
      kCommandLine, 0, option,
      "'" + name + "' is not an input of " + rules.name() + " (its inputs: " + names + ")");
}

struct Sweep {
  std::string name;
  double from = 0.0, to = 0.0;
  int steps = 0;
};

Sweep ParseSweep(const std::string& text) {
  const std::string expected = "NAME=FROM:TO:STEPS";
  const auto [name, range] = SplitAssignment(text, "--table", expected);
  const std::size_t c1 = range.find(':');
  const std::size_t c2 = c1 == std::string::npos ? c1 : range.find(':', c1 + 1);
  if (c2 == std::string::npos || range.find(':', c2 + 1) != std::string::npos) {
    throw InputError(kCommandLine, 0, "--table", "expected " + expected + ", found '" + text + "'");
  }
  Sweep sweep{name, ParseNumber(range.substr(0, c1), "--table", text),
              ParseNumber(range.substr(c1 + 1, c2 - c1 - 1), "--table", text), 0};
  const std::string steps = range.substr(c2 + 1);
  const auto [ptr, ec] = std::from_chars(steps.data(), steps.data() + steps.size(), sweep.steps);
  if (steps.empty() || ec != std::errc() || ptr != steps.data() + steps.size() || sweep.steps < 2) {
    throw InputError(kCommandLine, 0, "--table",
                     "expected STEPS to be a whole number of at least 2, found '" + steps + "'");
  }
  return sweep;
}

void Run(const FuzzyOptions& options, CommandContext& context) {
  if (!options.out.empty()) CheckOutputExtension(options.out, "--out", {".csv"}, "CSV");
  const control::fuzzy::RuleBase rules = control::fuzzy::RuleBase::LoadFile(options.rules);
  control::fuzzy::FuzzyValues inputs;
  for (const std::string& set : options.sets) {
    const auto [name, value] = SplitAssignment(set, "--set", "NAME=VALUE");
    CheckInputName(rules, name, "--set");
    inputs[name] = ParseNumber(value, "--set", set);
  }
  std::optional<Sweep> sweep;
  if (!options.table.empty()) {
    sweep = ParseSweep(options.table);
    CheckInputName(rules, sweep->name, "--table");
    inputs[sweep->name] = sweep->from;
  }
  for (const auto& v : rules.inputs()) {
    if (!inputs.count(v.name)) {
      throw InputError(kCommandLine, 0, "--set",
                       "missing a value for input '" + v.name + "' (range " +
                           FormatDouble(v.minimum) + " to " + FormatDouble(v.maximum) + ")");
    }
  }

  control::fuzzy::RuleBaseEvaluator evaluator = rules.NewEvaluator();
  if (!sweep) {
    for (const auto& [name, value] : evaluator.Evaluate(inputs)) {
      context.out << name << " = " << FormatDouble(value) << "\n";
    }
    return;
  }
  std::vector<std::string> header{sweep->name};
  for (const auto& v : rules.outputs()) header.push_back(v.name);
  std::string csv = CsvRow(header);
  for (int i = 0; i < sweep->steps; ++i) {
    const double x = sweep->from + (sweep->to - sweep->from) * i / (sweep->steps - 1);
    inputs[sweep->name] = x;
    const control::fuzzy::FuzzyValues outputs = evaluator.Evaluate(inputs);
    std::vector<std::string> row{FormatDouble(x)};
    for (const auto& v : rules.outputs()) row.push_back(FormatDouble(outputs.at(v.name)));
    csv += CsvRow(row);
  }
  if (options.out.empty()) {
    context.out << csv;
  } else {
    WriteFileAtomically(options.out, csv);
  }
}

}  // namespace

void AddFuzzyCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<FuzzyOptions>();
  CLI::App* command = app.add_subcommand(
      "fuzzy", "Evaluate a fuzzy rule base (FLL, FIS or FCL) for given inputs, or sweep one input");
  command->add_option("rules", options->rules, "the rule file (.fll, .fis or .fcl)")
      ->required()
      ->transform(AssetArgument());
  command->add_option("--set", options->sets, "an input value NAME=VALUE (repeatable)");
  command->add_option("--table", options->table,
                      "sweep input NAME over STEPS values from FROM to TO: NAME=FROM:TO:STEPS; "
                      "writes CSV");
  command->add_option("--out", options->out, "with --table: write the CSV here (atomically)");
  command->callback([options, &context]() { Run(*options, context); });
}

}  // namespace kitchensim::cli
