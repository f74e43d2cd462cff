#include "control/petri/net_export.h"

#include <cmath>
#include <sstream>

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
  std::ostringstream out;
  out << "digraph \"" << DotEscape(net.name()) << "\" {\n";
  out << "  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n";
  for (std::size_t pr = 0; pr < net.processes().size(); ++pr) {
    out << "  subgraph \"cluster_" << DotEscape(net.processes()[pr].name) << "\" {\n";
    out << "    label=\"" << DotEscape(net.processes()[pr].name) << "\";\n";
    for (std::size_t i = 0; i < net.places().size(); ++i) {
      const Place& p = net.places()[i];
      if (p.process != static_cast<int>(pr)) continue;
      std::string label = DotEscape(p.name);
      if (!p.skill.empty() && p.skill != p.name) label += "\\n(" + DotEscape(p.skill) + ")";
      const int tokens = marking.at(i);
      if (tokens > 3) {
        label += "\\n" + std::to_string(tokens) + " tokens";
      } else if (tokens > 0) {
        label += "\\n";
        for (int k = 0; k < tokens; ++k) label += "\u2022";
      }
      out << "    \"p_" << DotEscape(p.name)
          << "\" [shape=" << (IsGoal(net, static_cast<int>(i)) ? "doublecircle" : "circle")
          << ", label=\"" << label << "\"];\n";
    }
    out << "  }\n";
  }
  for (const Transition& t : net.transitions()) {
    std::string label = DotEscape(t.name);
    if (t.guard.kind != GuardKind::kAlways) label += "\\n[" + DotEscape(Describe(t.guard)) + "]";
    out << "  \"t_" << DotEscape(t.name) << "\" [shape=box, style=filled, fillcolor=black, "
        << "fontcolor=white, height=0.2, label=\"" << label << "\"];\n";
    for (const Arc& a : t.inputs) {
      out << "  \"p_" << DotEscape(net.places()[a.place].name) << "\" -> \"t_" << DotEscape(t.name)
          << "\"";
      if (a.weight != 1) out << " [label=\"" << a.weight << "\"]";
      out << ";\n";
    }
    for (const Arc& a : t.outputs) {
      out << "  \"t_" << DotEscape(t.name) << "\" -> \"p_" << DotEscape(net.places()[a.place].name)
          << "\"";
      if (a.weight != 1) out << " [label=\"" << a.weight << "\"]";
      out << ";\n";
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
