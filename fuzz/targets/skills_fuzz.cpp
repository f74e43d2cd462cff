// The skill library (control/skills/skill_library.cpp, the lead's), through its public loader as
// it is: a skill file, with the rule bases it names resolved against the shipped ones.

#include "control/skills/skill_library.h"
#include "fuzz/fuzz_support.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(fuzz::AsText(data, size));
  const std::string name = (fuzz::WorkDir() / "skills" / "fuzz.yaml").string();
  fuzz::ExpectOnlyInputErrors([&] { control::SkillLibrary::LoadStrings({{text, name}}); });
  return 0;
}
