// FLL rule files through fuzzylite's FllImporter.

#include "fuzz/targets/rule_base_fuzz.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzRuleBase(data, size, control::fuzzy::RuleFormat::kFll, "rules.fll");
  return 0;
}
