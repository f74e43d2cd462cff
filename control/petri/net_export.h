#pragma once

#include <string>

#include "control/petri/net.h"

namespace kitchensim::control::petri {

/// A readable listing: processes, places with their skills and tokens, transitions with arcs and
/// guards, then the structural conflicts (places where the decision unit chooses) and the dead
/// ends (places from which the process goal cannot be reached).
std::string FormatNetText(const PetriNet& net);

/// Graphviz DOT: places as circles (tokens as dots, skill under the name), transitions as bars,
/// arc weights above 1 as labels, one cluster per process; the goal places have a double ring.
std::string FormatNetDot(const PetriNet& net, const Marking& marking);

/// PNML (ISO/IEC 15909-2) place/transition net with the initial marking, arc inscriptions and a
/// grid layout, so that PNML tools (PIPE, TINA, ...) open it. Guards and skills are not part of
/// a P/T net; they are kept in a <toolspecific tool="kitchensim"> element that tools ignore.
std::string FormatNetPnml(const PetriNet& net);

}  // namespace kitchensim::control::petri
