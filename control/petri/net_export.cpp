#include "control/petri/net_export.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace kitchensim::control::petri {
namespace {

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string DotEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string ArcList(const PetriNet& net, const std::vector<Arc>& arcs) {
  std::string out;
  for (const Arc& a : arcs) {
    if (!out.empty()) out += ", ";
    out += net.places()[a.place].name;
    if (a.weight != 1) out += "*" + std::to_string(a.weight);
  }
  return out.empty() ? "-" : out;
}

bool IsGoal(const PetriNet& net, int place) {
  for (const Process& p : net.processes()) {
    if (p.goal == place) return true;
  }
  return false;
}

std::string TokenText(int tokens) {
  if (tokens > 3) return "\\n" + std::to_string(tokens) + " tokens";
  std::string dots = tokens > 0 ? "\\n" : "";
  for (int k = 0; k < tokens; ++k) dots += "\u2022";
  return dots;
}

// Where the DOT picture puts things: the process each transition belongs to, the permit
// places, and a rank along the main flow (breadth-first from the initial marking, permits
// left out), so that arcs going back (a camera switch back, a loop to the start) can be told
// from the flow and do not pull the layout into one column.
struct DotLayout {
  std::set<int> permits;
  std::map<int, int> permit_reads;  // transitions of the permit's process that read it
  std::map<int, int> first_reader;
  std::vector<int> transition_process;
  std::vector<int> place_rank, transition_rank;

  // a read of a permit by a transition of its own process: an input and an output arc
  bool IsPermitRead(const PetriNet& net, int transition, int place) const {
    if (!permits.count(place)) return false;
    const Transition& t = net.transitions()[transition];
    bool in = false, out = false;
    for (const Arc& a : t.inputs) in = in || a.place == place;
    for (const Arc& a : t.outputs) out = out || a.place == place;
    return in && out && transition_process[transition] == net.places()[place].process;
  }
};

DotLayout LayOut(const PetriNet& net) {
  DotLayout d;
  for (const Process& p : net.processes()) {
    if (p.permit >= 0) d.permits.insert(p.permit);
  }
  const std::size_t n_places = net.places().size();
  const std::size_t n_transitions = net.transitions().size();
  // a transition is drawn in the process of its first arc that is no permit
  d.transition_process.assign(n_transitions, 0);
  for (std::size_t k = 0; k < n_transitions; ++k) {
    const Transition& t = net.transitions()[k];
    std::vector<Arc> arcs = t.inputs;
    arcs.insert(arcs.end(), t.outputs.begin(), t.outputs.end());
    for (const Arc& a : arcs) {
      if (!d.permits.count(a.place)) {
        d.transition_process[k] = net.places()[a.place].process;
        break;
      }
    }
  }
  for (std::size_t k = 0; k < n_transitions; ++k) {
    for (const int permit : d.permits) {
      if (!d.IsPermitRead(net, static_cast<int>(k), permit)) continue;
      if (d.permit_reads[permit]++ == 0) d.first_reader[permit] = static_cast<int>(k);
    }
  }
  // ranks: places at even, transitions at odd steps from the initially marked places
  constexpr int kUnranked = 1 << 20;
  d.place_rank.assign(n_places, kUnranked);
  d.transition_rank.assign(n_transitions, kUnranked);
  std::deque<int> queue;
  for (std::size_t i = 0; i < n_places; ++i) {
    if (net.places()[i].initial_tokens > 0 && !d.permits.count(static_cast<int>(i))) {
      d.place_rank[i] = 0;
      queue.push_back(static_cast<int>(i));
    }
  }
  while (!queue.empty()) {
    const int place = queue.front();
    queue.pop_front();
    for (std::size_t k = 0; k < n_transitions; ++k) {
      const Transition& t = net.transitions()[k];
      const bool fed = std::any_of(t.inputs.begin(), t.inputs.end(),
                                   [&](const Arc& a) { return a.place == place; });
      if (!fed || d.transition_rank[k] != kUnranked) continue;
      d.transition_rank[k] = d.place_rank[place] + 1;
      for (const Arc& a : t.outputs) {
        if (d.permits.count(a.place) || d.place_rank[a.place] != kUnranked) continue;
        d.place_rank[a.place] = d.transition_rank[k] + 1;
        queue.push_back(a.place);
      }
    }
  }
  return d;
}

}  // namespace

std::string FormatNetText(const PetriNet& net) {
  std::ostringstream out;
  out << "net " << net.name() << " (" << net.places().size() << " places, "
      << net.transitions().size() << " transitions)\n";
  out << "processes:\n";
  for (const Process& p : net.processes()) {
    out << "  " << p.name << ": goal " << net.places()[p.goal].name << ", priority " << p.priority
        << (p.permit >= 0 ? ", preemptible" : "") << "\n";
  }
  out << "places:\n";
  for (const Place& p : net.places()) {
    out << "  " << p.name << " [" << net.processes()[p.process].name << "]";
    if (!p.skill.empty()) out << " skill " << p.skill;
    if (p.initial_tokens > 0) out << " tokens " << p.initial_tokens;
    out << "\n";
  }
  out << "transitions:\n";
  for (const Transition& t : net.transitions()) {
    out << "  " << t.name << ": " << ArcList(net, t.inputs) << " -> " << ArcList(net, t.outputs)
        << " when " << Describe(t.guard) << (t.optional_switch ? " (switch)" : "") << "\n";
  }
  out << "conflicts (places with more than one output transition):";
  const std::vector<int> conflicts = net.StructuralConflicts();
  if (conflicts.empty()) out << " none";
  out << "\n";
  for (int p : conflicts) {
    out << "  " << net.places()[p].name << ":";
    for (const auto& e : net.successors()[p]) out << " " << net.transitions()[e.transition].name;
    out << "\n";
  }
  out << "dead ends (goal unreachable):";
  const std::vector<int> dead = net.DeadEnds();
  if (dead.empty()) out << " none";
  out << "\n";
  for (int p : dead) out << "  " << net.places()[p].name << "\n";
  return out.str();
}

std::string FormatNetDot(const PetriNet& net, const Marking& marking) {
  const DotLayout layout = LayOut(net);
  std::ostringstream out;
  out << "digraph \"" << DotEscape(net.name()) << "\" {\n";
  // left to right along the main flow; compound: the permit's one edge ends at a cluster
  out << "  rankdir=LR;\n  compound=true;\n  newrank=true;\n  nodesep=0.25;\n  ranksep=0.35;\n";
  out << "  node [fontname=\"Helvetica\", fontsize=11];\n  edge [arrowsize=0.6];\n";
  for (std::size_t pr = 0; pr < net.processes().size(); ++pr) {
    out << "  subgraph \"cluster_" << DotEscape(net.processes()[pr].name) << "\" {\n";
    out << "    label=\"" << DotEscape(net.processes()[pr].name) << "\";\n";
    for (std::size_t i = 0; i < net.places().size(); ++i) {
      const Place& p = net.places()[i];
      if (p.process != static_cast<int>(pr) || layout.permits.count(static_cast<int>(i))) continue;
      std::string label = DotEscape(p.name);
      if (!p.skill.empty() && p.skill != p.name) label += "\\n(" + DotEscape(p.skill) + ")";
      label += TokenText(marking.at(i));
      out << "    \"p_" << DotEscape(p.name)
          << "\" [shape=" << (IsGoal(net, static_cast<int>(i)) ? "doublecircle" : "ellipse")
          << ", label=\"" << label << "\"];\n";
    }
    for (std::size_t k = 0; k < net.transitions().size(); ++k) {
      if (layout.transition_process[k] != static_cast<int>(pr)) continue;
      const Transition& t = net.transitions()[k];
      std::string label = DotEscape(t.name);
      if (t.guard.kind != GuardKind::kAlways) label += "\\n[" + DotEscape(Describe(t.guard)) + "]";
      out << "    \"t_" << DotEscape(t.name) << "\" [shape=box, style=filled, fillcolor=black, "
          << "fontcolor=white, height=0.2, label=\"" << label << "\"];\n";
    }
    out << "  }\n";
  }
  // each permit once, with one edge to the cluster of the process whose every transition
  // reads it (an input and an output arc each: drawn per transition they buried the net)
  for (const int permit : layout.permits) {
    const Place& p = net.places()[permit];
    const std::string process = net.processes()[p.process].name;
    out << "  \"p_" << DotEscape(p.name) << "\" [shape=ellipse, style=dashed, label=\""
        << DotEscape(p.name) << TokenText(marking.at(permit)) << "\"];\n";
    const int reads = layout.permit_reads.at(permit);
    if (reads > 0) {
      out << "  \"p_" << DotEscape(p.name) << "\" -> \"t_"
          << DotEscape(net.transitions()[layout.first_reader.at(permit)].name)
          << "\" [lhead=\"cluster_" << DotEscape(process)
          << "\", style=dashed, constraint=false, label=\"read by all " << reads
          << " transitions of " << DotEscape(process) << "\"];\n";
    }
  }
  for (std::size_t k = 0; k < net.transitions().size(); ++k) {
    const Transition& t = net.transitions()[k];
    auto edge = [&](const std::string& from, const std::string& to, const Arc& a, bool back) {
      out << "  \"" << from << "\" -> \"" << to << "\"";
      std::vector<std::string> attributes;
      if (a.weight != 1) attributes.push_back("label=\"" + std::to_string(a.weight) + "\"");
      // an arc against the main flow (a switch back, a loop) does not rank the nodes
      if (back) attributes.push_back("constraint=false");
      if (!attributes.empty()) {
        out << " [";
        for (std::size_t i = 0; i < attributes.size(); ++i) out << (i ? ", " : "") << attributes[i];
        out << "]";
      }
      out << ";\n";
    };
    const std::string tn = "t_" + DotEscape(t.name);
    // a permit stays out of the ranking: taking it (preempting) and giving it back (resuming)
    // would otherwise rank one process after the other, side by side instead of stacked
    for (const Arc& a : t.inputs) {
      if (layout.IsPermitRead(net, static_cast<int>(k), a.place)) continue;
      edge("p_" + DotEscape(net.places()[a.place].name), tn, a,
           layout.permits.count(a.place) || layout.place_rank[a.place] > layout.transition_rank[k]);
    }
    for (const Arc& a : t.outputs) {
      if (layout.IsPermitRead(net, static_cast<int>(k), a.place)) continue;
      edge(
          tn, "p_" + DotEscape(net.places()[a.place].name), a,
          layout.permits.count(a.place) || layout.place_rank[a.place] <= layout.transition_rank[k]);
    }
  }
  out << "}\n";
  return out.str();
}

std::string FormatNetPnml(const PetriNet& net) {
  std::ostringstream out;
  const int columns = static_cast<int>(
      std::ceil(std::sqrt(static_cast<double>(net.places().size() + net.transitions().size()))));
  int cell = 0;
  const auto position = [&]() {
    const int x = 60 + 120 * (cell % columns);
    const int y = 60 + 120 * (cell / columns);
    ++cell;
    return "<graphics><position x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) +
           "\"/></graphics>";
  };
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">\n";
  out << "  <net id=\"" << XmlEscape(net.name())
      << "\" type=\"http://www.pnml.org/version-2009/grammar/ptnet\">\n";
  out << "    <name><text>" << XmlEscape(net.name()) << "</text></name>\n";
  out << "    <page id=\"page0\">\n";
  for (const Place& p : net.places()) {
    out << "      <place id=\"p_" << XmlEscape(p.name) << "\">\n";
    out << "        <name><text>" << XmlEscape(p.name) << "</text></name>\n";
    out << "        " << position() << "\n";
    if (p.initial_tokens > 0) {
      out << "        <initialMarking><text>" << p.initial_tokens << "</text></initialMarking>\n";
    }
    out << "        <toolspecific tool=\"kitchensim\" version=\"1\"><process>"
        << XmlEscape(net.processes()[p.process].name) << "</process>";
    if (!p.skill.empty()) out << "<skill>" << XmlEscape(p.skill) << "</skill>";
    out << "</toolspecific>\n";
    out << "      </place>\n";
  }
  for (const Transition& t : net.transitions()) {
    out << "      <transition id=\"t_" << XmlEscape(t.name) << "\">\n";
    out << "        <name><text>" << XmlEscape(t.name) << "</text></name>\n";
    out << "        " << position() << "\n";
    out << "        <toolspecific tool=\"kitchensim\" version=\"1\"><guard>"
        << XmlEscape(Describe(t.guard)) << "</guard>"
        << (t.optional_switch ? "<switch>true</switch>" : "") << "</toolspecific>\n";
    out << "      </transition>\n";
  }
  int arc_id = 0;
  const auto arc = [&](const std::string& source, const std::string& target, int weight) {
    out << "      <arc id=\"a" << arc_id++ << "\" source=\"" << XmlEscape(source) << "\" target=\""
        << XmlEscape(target) << "\">";
    if (weight != 1) out << "<inscription><text>" << weight << "</text></inscription>";
    out << "</arc>\n";
  };
  for (const Transition& t : net.transitions()) {
    for (const Arc& a : t.inputs) arc("p_" + net.places()[a.place].name, "t_" + t.name, a.weight);
    for (const Arc& a : t.outputs) arc("t_" + t.name, "p_" + net.places()[a.place].name, a.weight);
  }
  out << "    </page>\n  </net>\n</pnml>\n";
  return out.str();
}

}  // namespace kitchensim::control::petri
