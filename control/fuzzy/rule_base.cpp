#include "control/fuzzy/rule_base.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/message_text.h"
#include "control/fuzzy/rule_file_checks.h"

namespace kitchensim::control::fuzzy {
namespace {

// fuzzylite messages carry a trace after the first line ("{at ::load() [line:341]}") that
// points into fuzzylite's own sources, not into the user's file.
std::string FirstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
  return line;
}

// 1-based number of the first line of `text` that contains `needle`, or 0.
int LineContaining(const std::string& text, const std::string& needle) {
  if (needle.empty()) return 0;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find(needle) != std::string::npos) return number;
  }
  return 0;
}

// fuzzylite writes the offending token between angle brackets ("key <enabeld> not
// recognized"); the first line of the file holding that token is the best line we can name.
int LineOfOffendingToken(const std::string& text, const std::string& message) {
  std::size_t begin = message.find('<');
  while (begin != std::string::npos) {
    const std::size_t end = message.find('>', begin + 1);
    if (end == std::string::npos) break;
    const int line = LineContaining(text, message.substr(begin + 1, end - begin - 1));
    if (line > 0) return line;
    begin = message.find('<', end + 1);
  }
  return 0;
}

std::string TrimCopy(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::unique_ptr<fl::Engine> Import(const std::string& text, RuleFormat format) {
  switch (format) {
    case RuleFormat::kFll:
      return std::unique_ptr<fl::Engine>(fl::FllImporter().fromString(text));
    case RuleFormat::kFis:
      return std::unique_ptr<fl::Engine>(fl::FisImporter().fromString(text));
    case RuleFormat::kFcl:
      return std::unique_ptr<fl::Engine>(fl::FclImporter().fromString(text));
  }
  return nullptr;
}

// The importers log a rule they cannot parse and carry on with the rule unloaded; a rule base
// with a silently missing rule is exactly the error a user must see, so reload each rule here
// to obtain the message.
void CheckRules(fl::Engine& engine, const std::string& text, const std::string& name) {
  for (fl::RuleBlock* block : engine.ruleBlocks()) {
    for (fl::Rule* rule : block->rules()) {
      if (rule->isLoaded()) continue;
      std::string message = "the rule cannot be read";
      try {
        rule->load(&engine);
      } catch (const fl::Exception& e) {
        message = FirstLine(e.getWhat());
      }
      const std::string rule_text = TrimCopy(rule->getText());
      int line = LineContaining(text, rule_text);
      if (line == 0) line = LineOfOffendingToken(text, message);
      throw InputError(name, line, "rule",
                       EscapeInput(message, 200) + " in " + QuoteInput(rule_text, 200));
    }
  }
}

// FLL is read line by line, each section as it ends: the shortest prefix of the file that
// fuzzylite rejects ends on the line at fault. Found by bisection, a dozen imports at most.
int FirstRejectedLine(const std::string& text, RuleFormat format) {
  std::vector<std::size_t> line_ends;
  for (std::size_t i = text.find('\n'); i != std::string::npos; i = text.find('\n', i + 1)) {
    line_ends.push_back(i + 1);
  }
  if (line_ends.empty() || line_ends.back() != text.size()) line_ends.push_back(text.size());
  const auto rejects = [&](std::size_t lines) {
    try {
      Import(text.substr(0, line_ends[lines - 1]), format);
      return false;
    } catch (const std::exception&) {
      return true;
    }
  };
  std::size_t lo = 1, hi = line_ends.size();
  if (!rejects(hi)) return 0;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (rejects(mid)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return static_cast<int>(lo);
}

std::vector<FuzzyVariable> Describe(const std::vector<fl::Variable*>& variables) {
  std::vector<FuzzyVariable> out;
  for (const fl::Variable* v : variables) {
    FuzzyVariable info{v->getName(), v->getMinimum(), v->getMaximum(), {}, v->isLockValueInRange()};
    for (const fl::Term* term : v->terms()) info.terms.push_back(term->getName());
    out.push_back(std::move(info));
  }
  return out;
}

std::vector<fl::Variable*> AsVariables(const std::vector<fl::InputVariable*>& v) {
  return std::vector<fl::Variable*>(v.begin(), v.end());
}
std::vector<fl::Variable*> AsVariables(const std::vector<fl::OutputVariable*>& v) {
  return std::vector<fl::Variable*>(v.begin(), v.end());
}

void SetInputsByName(fl::Engine& engine, const RuleBase& rule_base, const FuzzyValues& inputs) {
  for (const auto& [key, value] : inputs) {
    if (rule_base.InputIndex(key) < 0) {
      std::string names;
      for (const FuzzyVariable& v : rule_base.inputs())
        names += (names.empty() ? "" : ", ") + v.name;
      throw InputError(rule_base.name(), 0, key, "unknown input (the inputs are: " + names + ")");
    }
    if (!std::isfinite(value)) {
      throw InputError(rule_base.name(), 0, key, "expected a finite number");
    }
  }
  for (std::size_t i = 0; i < rule_base.inputs().size(); ++i) {
    const std::string& input = rule_base.inputs()[i].name;
    const auto it = inputs.find(input);
    if (it == inputs.end()) throw InputError(rule_base.name(), 0, input, "missing input value");
    engine.getInputVariable(i)->setValue(it->second);
  }
}

FuzzyValues ReadOutputs(const fl::Engine& engine) {
  FuzzyValues out;
  for (const fl::OutputVariable* v : engine.outputVariables()) out[v->getName()] = v->getValue();
  return out;
}

}  // namespace

RuleFormat RuleFormatForPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".fll") return RuleFormat::kFll;
  if (ext == ".fis") return RuleFormat::kFis;
  if (ext == ".fcl") return RuleFormat::kFcl;
  throw InputError(path.string(), 0, "",
                   "unknown rule file type '" + ext + "' (expected .fll, .fis or .fcl)");
}

RuleBase RuleBase::LoadFile(const std::filesystem::path& path) {
  const RuleFormat format = RuleFormatForPath(path);
  return LoadString(ReadInputFile(path, limits::kMaxTextBytes, "rule"), format, path.string());
}

RuleBase RuleBase::LoadString(const std::string& text, RuleFormat format, const std::string& name) {
  // fuzzylite logs parse problems to std::cout, which would corrupt the CLI's output; every
  // problem is reported through InputError instead. The flag is fuzzylite's own global and
  // loading happens before episodes start, so no thread races on it.
  internal::CheckRuleTextLimits(text, name);
  fl::fuzzylite::setLogging(false);
  std::unique_ptr<fl::Engine> engine;
  try {
    engine = Import(text, format);
  } catch (const std::exception& e) {
    // fl::Exception, or a standard exception from fuzzylite's number parsing
    const auto* fl_exception = dynamic_cast<const fl::Exception*>(&e);
    const std::string message = FirstLine(fl_exception ? fl_exception->getWhat() : e.what());
    int line = format == RuleFormat::kFll ? FirstRejectedLine(text, format) : 0;
    if (line == 0) line = LineOfOffendingToken(text, message);
    throw InputError(name, line, "", EscapeInput(message, 200));
  }
  if (!engine) throw InputError(name, 0, "", "the rule file could not be read");
  CheckRules(*engine, text, name);
  internal::CheckEngine(*engine, text, format, name);
  return RuleBase(std::move(engine), name);
}

RuleBase::RuleBase(std::unique_ptr<fl::Engine> engine, std::string name)
    : engine_(std::move(engine)), name_(std::move(name)) {
  inputs_ = Describe(AsVariables(engine_->inputVariables()));
  outputs_ = Describe(AsVariables(engine_->outputVariables()));
}

RuleBase::RuleBase(RuleBase&&) noexcept = default;
RuleBase& RuleBase::operator=(RuleBase&&) noexcept = default;
RuleBase::~RuleBase() = default;

int RuleBase::InputIndex(const std::string& name) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (inputs_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RuleBase::OutputIndex(const std::string& name) const {
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (outputs_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

FuzzyValues RuleBase::Evaluate(const FuzzyValues& inputs) const {
  RuleBaseEvaluator evaluator(*this);
  return evaluator.Evaluate(inputs);
}

RuleBaseEvaluator RuleBase::NewEvaluator() const { return RuleBaseEvaluator(*this); }

RuleBaseEvaluator::RuleBaseEvaluator(const RuleBase& rule_base)
    : rule_base_(&rule_base), engine_(rule_base.engine_->clone()) {}

RuleBaseEvaluator::RuleBaseEvaluator(RuleBaseEvaluator&&) noexcept = default;
RuleBaseEvaluator& RuleBaseEvaluator::operator=(RuleBaseEvaluator&&) noexcept = default;
RuleBaseEvaluator::~RuleBaseEvaluator() = default;

void RuleBaseEvaluator::SetInput(std::size_t index, double value) {
  engine_->getInputVariable(index)->setValue(value);
}

void RuleBaseEvaluator::Process() { engine_->process(); }

double RuleBaseEvaluator::Output(std::size_t index) const {
  return engine_->getOutputVariable(index)->getValue();
}

FuzzyValues RuleBaseEvaluator::Evaluate(const FuzzyValues& inputs) {
  SetInputsByName(*engine_, *rule_base_, inputs);
  engine_->process();
  return ReadOutputs(*engine_);
}

}  // namespace kitchensim::control::fuzzy
