// The task net (control/petri/net_loader.cpp, the lead's) through its public loader, then the
// analyses and exports `kitchensim net` runs on a net that loads.

#include "control/petri/net_export.h"
#include "control/petri/net_loader.h"
#include "fuzz/fuzz_support.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(fuzz::AsText(data, size));
  fuzz::ExpectOnlyInputErrors([&] {
    const control::petri::PetriNet net = control::petri::LoadNetString(text, "net.yaml");
    control::petri::FormatNetText(net);
    control::petri::FormatNetDot(net, net.InitialMarking());
    control::petri::FormatNetPnml(net);
    net.StructuralConflicts();
    net.DeadEnds();
  });
  return 0;
}
