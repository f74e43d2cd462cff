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
#include "common/message_text.h"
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
    throw InputError(
        kCommandLine, 0, option,
        "expected a finite number, found " + QuoteInput(text) + " in " + QuoteInput(whole));
  }
  return value;
}

// The most rows a table may have: far more than a plot resolves, and the evaluation of ten
// million rows already takes about ten seconds.
constexpr std::int64_t kMaxTableSteps = 10'000'000;

// A value for `variable` from an option: inside its range, unless the rule base clamps it.
void CheckInRange(const control::fuzzy::FuzzyVariable& variable, double value,
                  const std::string& option, const std::string& whole) {
  if (variable.lock_range || (value >= variable.minimum && value <= variable.maximum)) return;
  throw InputError(kCommandLine, 0, option,
                   "expected a value of input '" + variable.name + "' in its range " +
                       FormatRange(variable.minimum, variable.maximum, "") + ", found " +
                       FormatNumber(value) + " in " + QuoteInput(whole));
}

// NAME=VALUE
std::pair<std::string, std::string> SplitAssignment(const std::string& text,
                                                    const std::string& option,
                                                    const std::string& expected) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(kCommandLine, 0, option,
                     "expected " + expected + ", found " + QuoteInput(text));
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
      QuoteInput(name) + " is not an input of " + rules.name() + " (its inputs: " + names + ")");
}

struct Sweep {
  std::string name;
  double from = 0.0, to = 0.0;
  std::int64_t steps = 0;
};

Sweep ParseSweep(const std::string& text) {
  const std::string expected = "NAME=FROM:TO:STEPS";
  const auto [name, range] = SplitAssignment(text, "--table", expected);
  const std::size_t c1 = range.find(':');
  const std::size_t c2 = c1 == std::string::npos ? c1 : range.find(':', c1 + 1);
  if (c2 == std::string::npos || range.find(':', c2 + 1) != std::string::npos) {
    throw InputError(kCommandLine, 0, "--table",
                     "expected " + expected + ", found " + QuoteInput(text));
  }
  Sweep sweep{name, ParseNumber(range.substr(0, c1), "--table", text),
              ParseNumber(range.substr(c1 + 1, c2 - c1 - 1), "--table", text), 0};
  const std::string steps = range.substr(c2 + 1);
  const auto [ptr, ec] = std::from_chars(steps.data(), steps.data() + steps.size(), sweep.steps);
  if (steps.empty() || ec != std::errc() || ptr != steps.data() + steps.size() || sweep.steps < 2 ||
      sweep.steps > kMaxTableSteps) {
    throw InputError(kCommandLine, 0, "--table",
                     "expected STEPS to be a whole number in [2, " +
                         std::to_string(kMaxTableSteps) + "], found " + QuoteInput(steps));
  }
  return sweep;
}

// One row per step, written as it is computed: a table is never held in memory whole.
void WriteTable(const control::fuzzy::RuleBase& rules, const Sweep& sweep,
                control::fuzzy::FuzzyValues inputs, std::ostream& out) {
  control::fuzzy::RuleBaseEvaluator evaluator = rules.NewEvaluator();
  std::vector<std::string> header{sweep.name};
  for (const auto& v : rules.outputs()) header.push_back(v.name);
  out << CsvRow(header);
  for (std::int64_t i = 0; i < sweep.steps; ++i) {
    const double x = sweep.from + (sweep.to - sweep.from) * static_cast<double>(i) /
                                      static_cast<double>(sweep.steps - 1);
    inputs[sweep.name] = x;
    const control::fuzzy::FuzzyValues outputs = evaluator.Evaluate(inputs);
    std::vector<std::string> row{FormatDouble(x)};
    for (const auto& v : rules.outputs()) row.push_back(FormatDouble(outputs.at(v.name)));
    out << CsvRow(row);
  }
}

void Run(const FuzzyOptions& options, CommandContext& context) {
  if (!options.out.empty()) CheckOutputExtension(options.out, "--out", {".csv"}, "CSV");
  const control::fuzzy::RuleBase rules = control::fuzzy::RuleBase::LoadFile(options.rules);
  control::fuzzy::FuzzyValues inputs;
  for (const std::string& set : options.sets) {
    const auto [name, value] = SplitAssignment(set, "--set", "NAME=VALUE");
    CheckInputName(rules, name, "--set");
    inputs[name] = ParseNumber(value, "--set", set);
    CheckInRange(rules.inputs()[rules.InputIndex(name)], inputs[name], "--set", set);
  }
  std::optional<Sweep> sweep;
  if (!options.table.empty()) {
    sweep = ParseSweep(options.table);
    CheckInputName(rules, sweep->name, "--table");
    const auto& variable = rules.inputs()[rules.InputIndex(sweep->name)];
    CheckInRange(variable, sweep->from, "--table", options.table);
    CheckInRange(variable, sweep->to, "--table", options.table);
    inputs[sweep->name] = sweep->from;
  }
  for (const auto& v : rules.inputs()) {
    if (!inputs.count(v.name)) {
      throw InputError(kCommandLine, 0, "--set",
                       "missing a value for input '" + v.name + "' (range " +
                           FormatDouble(v.minimum) + " to " + FormatDouble(v.maximum) + ")");
    }
  }

  if (!sweep) {
    control::fuzzy::RuleBaseEvaluator evaluator = rules.NewEvaluator();
    for (const auto& [name, value] : evaluator.Evaluate(inputs)) {
      context.out << name << " = " << FormatDouble(value) << "\n";
    }
    return;
  }
  if (options.out.empty()) {
    WriteTable(rules, *sweep, inputs, context.out);
  } else {
    AtomicFile file(options.out);
    WriteTable(rules, *sweep, inputs, file.stream());
    file.Commit();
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
