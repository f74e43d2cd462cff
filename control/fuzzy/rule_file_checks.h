#pragma once

#include <string>

#include "control/fuzzy/rule_base.h"

namespace fl {
class Engine;
}

namespace kitchensim::control::fuzzy::internal {

/// Limits checked before fuzzylite reads a rule file: its size, the length of a line and the
/// nesting of parentheses. fuzzylite builds a rule's antecedent and a Function term's formula as
/// trees that it evaluates and frees recursively, one call per operator; a line of at most
/// kMaxLineChars characters bounds that depth to a few thousand calls.
/// @throws InputError with `name` and the line at fault.
void CheckRuleTextLimits(const std::string& text, const std::string& name);

/// What fuzzylite accepts but no rule base can mean: a variable whose range is empty, reversed
/// or not finite; a term with a NaN or infinite parameter; a rule block without rules; an engine
/// without inputs, outputs or rule blocks.
/// @throws InputError naming the line of the variable, term or rule block (found in `text`).
void CheckEngine(const fl::Engine& engine, const std::string& text, RuleFormat format,
                 const std::string& name);

/// 1-based line of the first line of `text` holding `needle` as a whole word, searching from line
/// `from` on; 0 when absent.
int LineOfWord(const std::string& text, const std::string& needle, int from = 1);

inline constexpr std::size_t kMaxLineChars = 10000;

}  // namespace kitchensim::control::fuzzy::internal
