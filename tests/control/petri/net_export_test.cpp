#include "control/petri/net_export.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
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

// Arcs a transition of the main process has to and from main's permit (a read: in and out).
int PermitReads(const PetriNet& net, int permit) {
  int reads = 0;
  for (const Transition& t : net.transitions()) {
    bool in = false, out = false;
    for (const Arc& a : t.inputs) in = in || a.place == permit;
    for (const Arc& a : t.outputs) out = out || a.place == permit;
    bool main = false;
    for (const Arc& a : t.inputs)
      main = main || (a.place != permit && net.places()[a.place].process == 0);
    reads += in && out && main ? 1 : 0;
  }
  return reads;
}

TEST(NetExportTest, DotDrawsEveryNodeAndThePermitOnce) {
  const PetriNet net = LoadNetFile(kTasks + "case_study.yaml");
  const std::string dot = FormatNetDot(net, net.InitialMarking());
  EXPECT_EQ(dot.rfind("digraph \"case_study\" {", 0), 0u);
  EXPECT_EQ(Count(dot, "shape=ellipse") + Count(dot, "shape=doublecircle"),
            static_cast<int>(net.places().size()));
  EXPECT_EQ(Count(dot, "shape=box"), static_cast<int>(net.transitions().size()));
  EXPECT_EQ(Count(dot, "subgraph \"cluster_"), 2);
  // main's permit: read by each of its transitions, drawn once with one edge to the cluster
  int permit = -1;
  for (std::size_t i = 0; i < net.places().size(); ++i) {
    if (net.places()[i].name == "main_permit") permit = static_cast<int>(i);
  }
  ASSERT_GE(permit, 0);
  const int reads = PermitReads(net, permit);
  EXPECT_GT(reads, 20);
  int touching = 0;  // arcs to or from the permit: its reads, and preempting and resuming
  for (const Transition& t : net.transitions()) {
    for (const Arc& a : t.inputs) touching += a.place == permit ? 1 : 0;
    for (const Arc& a : t.outputs) touching += a.place == permit ? 1 : 0;
  }
  EXPECT_EQ(Count(dot, "\"p_main_permit\""), 2 + touching - 2 * reads)
      << "its node, its one edge to the cluster, and the arcs of the listener";
  EXPECT_NE(dot.find("lhead=\"cluster_main\""), std::string::npos);
  EXPECT_NE(dot.find("read by all " + std::to_string(reads) + " transitions of main"),
            std::string::npos);
  // every other arc is an edge: preempting and resuming take and give back the permit
  EXPECT_EQ(Count(dot, " -> "), ArcCount(net) - 2 * reads + 1);
}

// The picture graphviz's dot lays out (dot -Tplain): its size in inches and each node's centre.
struct DotPicture {
  double width = 0, height = 0;
  std::map<std::string, std::pair<double, double>> centre;
};

DotPicture LayOutWithDot(const std::string& dot) {
  const auto path = std::filesystem::temp_directory_path() / "kitchensim_net_export_test.dot";
  std::ofstream(path) << dot;
  FILE* pipe = ::popen(("dot -Tplain " + path.string()).c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  DotPicture picture;
  char line[4096];
  while (pipe && std::fgets(line, sizeof(line), pipe)) {
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    if (kind == "graph") {
      double scale = 0;
      in >> scale >> picture.width >> picture.height;
    } else if (kind == "node") {
      std::string name;
      double x = 0, y = 0;
      in >> name >> x >> y;
      if (name.size() > 1 && name.front() == '"') name = name.substr(1, name.size() - 2);
      picture.centre[name] = {x, y};
    }
  }
  if (pipe) ::pclose(pipe);
  std::filesystem::remove(path);
  return picture;
}

TEST(NetExportTest, TheCaseStudysPictureIsReadableAtAGlance) {
  // before: one column of every node, 11.6 x 59.8 in (1116 x 5745 px at dot's 96 dpi)
  const PetriNet net = LoadNetFile(kTasks + "case_study.yaml");
  const DotPicture picture = LayOutWithDot(FormatNetDot(net, net.InitialMarking()));
  EXPECT_GT(picture.width, picture.height) << picture.width << " x " << picture.height << " in";
  EXPECT_LT(picture.height, 0.5 * 59.8) << picture.width << " x " << picture.height << " in";
  // the main task reads left to right, the listener's cluster below it
  const std::vector<std::string> flow = {"p_localise_object", "p_approach_head", "p_grasp",
                                         "p_transport", "p_retreat"};
  for (std::size_t i = 1; i < flow.size(); ++i) {
    EXPECT_LT(picture.centre.at(flow[i - 1]).first, picture.centre.at(flow[i]).first)
        << flow[i - 1] << " before " << flow[i];
  }
  EXPECT_GT(picture.centre.at("p_grasp").second, picture.centre.at("p_search").second)
      << "main above listener";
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
