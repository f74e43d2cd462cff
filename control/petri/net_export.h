#pragma once

#include <string>

#include "control/petri/net.h"

namespace kitchensim::control::petri {

/// A readable listing: processes, places with their skills and tokens, transitions with arcs and
/// guards, then the structural conflicts (places where the decision unit chooses) and the dead
/// ends (places from which the process goal cannot be reached).
std::string FormatNetText(const PetriNet& net);

/// Graphviz DOT, laid out left to right along the main flow, one process's cluster above the
/// next: places as ellipses (tokens as dots, skill under the name; circles that hold a long
/// name take as much height as width), transitions as bars in their process's cluster, arc weights
/// above 1 as labels; the goal places have a double ring. A preemptible process's permit place is
/// drawn once, dashed, with one edge to its process's cluster instead of the two arcs every one of
/// its transitions has; arcs of other processes that take or give back the permit are drawn.
/// Arcs against the flow (switching back, loops) do not rank the nodes.
std::string FormatNetDot(const PetriNet& net, const Marking& marking);

/// PNML (ISO/IEC 15909-2) place/transition net with the initial marking, arc inscriptions and a
/// grid layout, so that PNML tools (PIPE, TINA, ...) open it. Guards and skills are not part of
/// a P/T net; they are kept in a <toolspecific tool="kitchensim"> element that tools ignore.
std::string FormatNetPnml(const PetriNet& net);

}  // namespace kitchensim::control::petri
