#pragma once

// The fuzzy rule bases (FLL, FIS, FCL through fuzzylite): a rule base that loads is also
// evaluated at the ends and the middle of every input's range, as `kitchensim fuzzy` and the
// skills' quality terms would.

#include <string>

#include "control/fuzzy/rule_base.h"
#include "fuzz/fuzz_support.h"

namespace kitchensim::fuzz {

inline void FuzzRuleBase(const std::uint8_t* data, std::size_t size,
                         control::fuzzy::RuleFormat format, const std::string& name) {
  const std::string text(AsText(data, size));
  ExpectOnlyInputErrors([&] {
    const auto rules = control::fuzzy::RuleBase::LoadString(text, format, name);
    for (const double at : {0.0, 0.5, 1.0}) {
      control::fuzzy::FuzzyValues inputs;
      for (const auto& v : rules.inputs())
        inputs[v.name] = v.minimum + at * (v.maximum - v.minimum);
      rules.Evaluate(inputs);
    }
  });
}

}  // namespace kitchensim::fuzz
