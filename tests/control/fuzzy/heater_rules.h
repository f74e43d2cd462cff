#pragma once

// A Mamdani engine of the kind found in fuzzylite's examples, written here: a heater's power from
// the temperature. Line 1 is "Engine: heater"; the rule block starts on line 18, its rules are on
// lines 24 and 25 (the rule base tests name these lines).

namespace kitchensim::testing_support {

inline constexpr const char* kHeaterFll = R"(Engine: heater
InputVariable: temperature
  enabled: true
  range: 0.000 40.000
  lock-range: false
  term: cold Ramp 20.000 0.000
  term: hot Ramp 20.000 40.000
OutputVariable: power
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 1000
  default: nan
  lock-previous: false
  term: low Triangle 0.000 0.000 1.000
  term: high Triangle 0.000 1.000 1.000
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if temperature is cold then power is high
  rule: if temperature is hot then power is low
)";

}  // namespace kitchensim::testing_support
