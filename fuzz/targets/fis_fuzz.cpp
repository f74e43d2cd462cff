// FIS rule files through fuzzylite's FisImporter.

#include "fuzz/targets/rule_base_fuzz.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzRuleBase(data, size, control::fuzzy::RuleFormat::kFis, "rules.fis");
  return 0;
}
