#include "control/petri/net_export.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "control/petri/net_loader.h"

namespace kitchensim::control::petri {
namespace {

const std::string kTasks = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/tasks/";

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + 1)) {
    ++n;
  }
  return n;
}

int ArcCount(const PetriNet& net) {
  int arcs = 0;
  for (const Transition& t : net.transitions()) arcs += t.inputs.size() + t.outputs.size();
  return arcs;
}

TEST(NetExportTest, PnmlHoldsEveryPlaceTransitionArcAndTheMarking) {
  const PetriNet net = LoadNetFile(kTasks + "case_study.yaml");
  const std::string pnml = FormatNetPnml(net);
  EXPECT_EQ(pnml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u);
  EXPECT_NE(pnml.find("<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">"),
            std::string::npos);
  EXPECT_NE(pnml.find("type=\"http://www.pnml.org/version-2009/grammar/ptnet\""),
            std::string::npos);
  EXPECT_EQ(Count(pnml, "<place id="), static_cast<int>(net.places().size()));
  EXPECT_EQ(Count(pnml, "<transition id="), static_cast<int>(net.transitions().size()));
  EXPECT_EQ(Count(pnml, "<arc id="), ArcCount(net));
  // two initially marked task places and the main task's permit
  EXPECT_EQ(Count(pnml, "<initialMarking><text>1</text></initialMarking>"), 3);
  // every element that opens closes (well-formedness on the element level)
  for (const char* tag : {"place", "transition", "page", "net", "pnml", "name", "toolspecific"}) {
    EXPECT_EQ(Count(pnml, std::string("<") + tag + ">") + Count(pnml, std::string("<") + tag + " "),
              Count(pnml, std::string("</") + tag + ">"))
        << tag;
  }
}

TEST(NetExportTest, PnmlWritesArcWeightsAsInscriptions) {
  const PetriNet net = LoadNetString(R"(net: w
goal: b
places: [{name: a, tokens: 2}, b]
transitions: [{name: t, from: [{place: a, weight: 2}], to: [b]}]
)",
                                     "w.yaml");
  const std::string pnml = FormatNetPnml(net);
  EXPECT_NE(pnml.find("<arc id=\"a0\" source=\"p_a\" target=\"t_t\"><inscription><text>2</text>"),
            std::string::npos);
  EXPECT_NE(pnml.find("<initialMarking><text>2</text></initialMarking>"), std::string::npos);
}

TEST(NetExportTest, DotHasOneNodePerPlaceAndTransitionAndOneEdgePerArc) {
  const PetriNet net = LoadNetFile(kTasks + "case_study.yaml");
  const std::string dot = FormatNetDot(net, net.InitialMarking());
  EXPECT_EQ(dot.rfind("digraph \"case_study\" {", 0), 0u);
  EXPECT_EQ(Count(dot, "shape=circle") + Count(dot, "shape=doublecircle"),
            static_cast<int>(net.places().size()));
  EXPECT_EQ(Count(dot, "shape=box"), static_cast<int>(net.transitions().size()));
  EXPECT_EQ(Count(dot, " -> "), ArcCount(net));
  EXPECT_EQ(Count(dot, "subgraph \"cluster_"), 2);
}

TEST(NetExportTest, TextListsConflictsAndDeadEnds) {
  const PetriNet net = LoadNetString(R"(net: trap
goal: done
places: [{name: start, tokens: 1}, trap, done]
transitions:
  - {name: ok, from: [start], to: [done]}
  - {name: fall, from: [start], to: [trap]}
)",
                                     "trap.yaml");
  const std::string text = FormatNetText(net);
  EXPECT_NE(text.find("  start: ok fall\n"), std::string::npos) << text;
  EXPECT_NE(text.find("dead ends (goal unreachable):\n  trap\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace kitchensim::control::petri
