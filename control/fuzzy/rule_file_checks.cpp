#include "control/fuzzy/rule_file_checks.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <sstream>
#include <vector>

#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/message_text.h"

namespace kitchensim::control::fuzzy::internal {
namespace {

using Words = std::vector<std::string>;

// A line without its comment (FLL '#', FIS '%' and '#', FCL '//'), split into words at blanks
// and at the punctuation of the three formats.
Words SplitLine(std::string line) {
  for (const char* marker : {"#", "%", "//"}) {
    const std::size_t at = line.find(marker);
    if (at != std::string::npos) line.resize(at);
  }
  Words words(1);
  for (const char c : line) {
    if (std::isspace(static_cast<unsigned char>(c)) ||
        std::string_view(":=',[]();").find(c) != std::string_view::npos) {
      if (!words.back().empty()) words.emplace_back();
    } else {
      words.back() += c;
    }
  }
  if (words.back().empty()) words.pop_back();
  return words;
}

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// The first line from `from` on whose words satisfy `match`; 0 when none does.
int FindLine(const std::string& text, int from, const std::function<bool(const Words&)>& match) {
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number >= from && match(SplitLine(line))) return number;
  }
  return 0;
}

int LineOfVariable(const std::string& text, RuleFormat format, const std::string& variable) {
  return FindLine(text, 1, [&](const Words& w) {
    if (w.size() < 2 || w[1] != variable) return false;
    switch (format) {
      case RuleFormat::kFll:
        return w[0] == "InputVariable" || w[0] == "OutputVariable";
      case RuleFormat::kFis:
        return w[0] == "Name";
      case RuleFormat::kFcl:
        return EqualsIgnoringCase(w[0], "FUZZIFY") || EqualsIgnoringCase(w[0], "DEFUZZIFY");
    }
    return false;
  });
}

// The line of `key` ("range", a term) at or after the variable's definition, else the definition.
int LineInVariable(const std::string& text, RuleFormat format, const std::string& variable,
                   const std::function<bool(const Words&)>& match) {
  const int definition = LineOfVariable(text, format, variable);
  const int line = FindLine(text, std::max(definition, 1), match);
  return line > 0 ? line : definition;
}

int LineOfRuleBlock(const std::string& text, RuleFormat format, const std::string& block) {
  return FindLine(text, 1, [&](const Words& w) {
    if (w.empty()) return false;
    switch (format) {
      case RuleFormat::kFll:
        return w[0] == "RuleBlock" && (w.size() > 1 ? w[1] == block : block.empty());
      case RuleFormat::kFis:
        return w[0] == "Rules";
      case RuleFormat::kFcl:
        return EqualsIgnoringCase(w[0], "RULEBLOCK") && (w.size() < 2 || w[1] == block);
    }
    return false;
  });
}

bool IsNonFinite(const std::string& word) {
  std::string lower = word;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!lower.empty() && (lower[0] == '-' || lower[0] == '+')) lower.erase(0, 1);
  return lower == "nan" || lower == "inf" || lower == "infinity";
}

void CheckVariable(const fl::Variable& v, const std::string& text, RuleFormat format,
                   const std::string& name, const char* kind) {
  const std::string key = std::string(kind) + "." + v.getName();
  const double lo = v.getMinimum(), hi = v.getMaximum();
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    const int line = LineInVariable(text, format, v.getName(), [](const Words& w) {
      return !w.empty() && EqualsIgnoringCase(w[0], "range");
    });
    throw InputError(name, line, key + ".range",
                     "expected a range [minimum, maximum] of finite numbers with minimum below "
                     "maximum, found [" +
                         FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
  }
  for (const fl::Term* term : v.terms()) {
    // a Function term's parameter is its formula; every other term's are numbers
    if (dynamic_cast<const fl::Function*>(term) != nullptr) continue;
    std::istringstream words(term->parameters());
    std::string word;
    while (words >> word) {
      if (!IsNonFinite(word)) continue;
      const std::string& term_name = term->getName();
      const int line = LineInVariable(text, format, v.getName(), [&](const Words& w) {
        return w.size() > 1 && w[1] == term_name &&
               (EqualsIgnoringCase(w[0], "term") || w[0].rfind("MF", 0) == 0);
      });
      throw InputError(name, line, key + ".term." + term_name,
                       "expected finite parameters, found " + QuoteInput(word));
    }
  }
}

}  // namespace

int LineOfWord(const std::string& text, const std::string& needle, int from) {
  if (needle.empty()) return 0;
  return FindLine(text, from,
                  [&](const Words& w) { return std::find(w.begin(), w.end(), needle) != w.end(); });
}

void CheckRuleTextLimits(const std::string& text, const std::string& name) {
  CheckInputSize(text, name, limits::kMaxTextBytes, "rule");
  std::size_t start = 0;
  for (int line = 1; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (end - start > kMaxLineChars) {
      throw InputError(name, line, "",
                       "a line of " + std::to_string(end - start) +
                           " characters; a rule file's "
                           "lines may hold at most " +
                           std::to_string(kMaxLineChars));
    }
    start = end + 1;
  }
  CheckBracketNesting(text, name, "(", ")");
}

void CheckEngine(const fl::Engine& engine, const std::string& text, RuleFormat format,
                 const std::string& name) {
  if (engine.numberOfInputVariables() == 0) {
    throw InputError(name, 0, "inputs", "the rule base has no input variable");
  }
  if (engine.numberOfOutputVariables() == 0) {
    throw InputError(name, 0, "outputs", "the rule base has no output variable");
  }
  if (engine.numberOfRuleBlocks() == 0) {
    throw InputError(name, 0, "rule_blocks", "the rule base has no rule block");
  }
  for (const fl::InputVariable* v : engine.inputVariables()) {
    CheckVariable(*v, text, format, name, "inputs");
  }
  for (const fl::OutputVariable* v : engine.outputVariables()) {
    CheckVariable(*v, text, format, name, "outputs");
  }
  for (const fl::RuleBlock* block : engine.ruleBlocks()) {
    if (block->numberOfRules() == 0) {
      throw InputError(name, LineOfRuleBlock(text, format, block->getName()),
                       "rule_blocks." + block->getName(),
                       "the rule block " + QuoteInput(block->getName()) + " has no rules");
    }
  }
  std::string status;
  if (!engine.isReady(&status)) {
    // fuzzylite lists every problem, one per line, naming the element in angle brackets
    std::string first = status.substr(0, status.find('\n'));
    first.erase(0, first.find_first_not_of("- \t"));
    int line = 0;
    const std::size_t open = first.find('<');
    const std::size_t close = open == std::string::npos ? open : first.find('>', open);
    if (close != std::string::npos)
      line = LineOfWord(text, first.substr(open + 1, close - open - 1));
    throw InputError(name, line, "", "the rule base is incomplete: " + EscapeInput(first, 200));
  }
}

}  // namespace kitchensim::control::fuzzy::internal
