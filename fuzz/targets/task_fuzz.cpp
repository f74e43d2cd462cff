// The task file (control/task/task_definition.cpp and parameters.cpp, the lead's) through its
// public loader: the net with its skills:, resources:, robot:, hearing:, association:,
// policies: and conditions: sections, every name bound against the standard vocabulary, the
// skill files it names resolved against the shipped ones; then the exports `kitchensim net`
// writes of a task that loads.

#include "control/petri/net_export.h"
#include "control/task/task_definition.h"
#include "control/task/vocabulary.h"
#include "fuzz/fuzz_support.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const control::Vocabulary vocabulary = control::StandardVocabulary();
  const std::string text(fuzz::AsText(data, size));
  // in input/, so that the shipped task's "skills: [../skills]" names the shipped skills
  const std::string name = (fuzz::WorkDir() / "input" / "task.yaml").string();
  fuzz::ExpectOnlyInputErrors([&] {
    const auto task = control::TaskDefinition::LoadString(text, name, vocabulary);
    const control::petri::PetriNet& net = task->net();
    control::petri::FormatNetText(net);
    control::petri::FormatNetDot(net, net.InitialMarking());
    control::petri::FormatNetPnml(net);
    task->policy_names();
  });
  return 0;
}
