#include "control/petri/net.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "common/input_error.h"
#include "control/petri/net_loader.h"

namespace kitchensim::control::petri {
namespace {

// Fig. 2 style sequence with one choice, a weighted join and a listener that preempts.
const char* kNet = R"(net: sample
processes:
  - {name: main, goal: done, preemptible: true}
  - {name: listener, goal: listening, priority: 1}
places:
  - {name: localise, skill: localise_stereo, tokens: 1}
  - {name: head, skill: approach_head_stereo}
  - {name: hand, skill: approach_palm_camera}
  - {name: parts, tokens: 1}
  - done
  - {name: listening, skill: listen, tokens: 1, process: listener}
  - {name: react, skill: search_fallen_object, process: listener}
transitions:
  - {name: to_head, from: [localise], to: [head], guard: leave}
  - {name: to_hand, from: [localise], to: [hand], guard: leave}
  - {name: head_to_hand, from: [head], to: [hand], switch: true}
  - {name: head_done, from: [head, {place: parts, weight: 1}], to: [done], guard: leave}
  - {name: hand_done, from: [hand], to: [done], guard: {condition: grasped}}
  - {name: heard, from: [listening], to: [react], guard: {event: impact}, preempts: main}
  - {name: handled, from: [react], to: [listening], guard: leave, resumes: main}
)";

class NetTest : public ::testing::Test {
 protected:
  PetriNet net_ = LoadNetString(kNet, "sample.yaml");
  int T(const std::string& name) const { return net_.TransitionIndex(name); }
  int P(const std::string& name) const { return net_.PlaceIndex(name); }
};

TEST_F(NetTest, GuardsDecideWhichTokenEnabledTransitionsAreEnabled) {
  const Marking m = net_.InitialMarking();
  EXPECT_TRUE(net_.Enabled(m, {}).empty());  // every transition waits for a guard
  const NetSignals left = SignalsFromNames(net_, {}, {}, {"localise_stereo"});
  EXPECT_EQ(net_.Enabled(m, left), (std::vector<int>{T("to_head"), T("to_hand")}));
  const NetSignals impact = SignalsFromNames(net_, {"impact"}, {}, {});
  EXPECT_EQ(net_.Enabled(m, impact), std::vector<int>{T("heard")});
}

TEST_F(NetTest, FiringMovesTokensByArcWeight) {
  Marking m = net_.InitialMarking();
  net_.Fire(m, T("to_head"));
  EXPECT_EQ(m[P("localise")], 0);
  EXPECT_EQ(m[P("head")], 1);
  net_.Fire(m, T("head_done"));
  EXPECT_EQ(m[P("parts")], 0);
  EXPECT_EQ(m[P("done")], 1);
  EXPECT_THROW(net_.Fire(m, T("head_done")), std::logic_error);
}

TEST_F(NetTest, TwoTransitionsCompetingForOneTokenAreAConflict) {
  const Marking m = net_.InitialMarking();
  const NetSignals left = SignalsFromNames(net_, {}, {}, {"localise_stereo"});
  const auto conflicts = net_.Conflicts(m, net_.Enabled(m, left));
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_EQ(conflicts[0], (std::vector<int>{T("to_head"), T("to_hand")}));
  // the same two transitions with two tokens are no conflict: both can fire
  Marking two = m;
  two[P("localise")] = 2;
  EXPECT_TRUE(net_.Conflicts(two, net_.Enabled(two, left)).empty());
}

TEST_F(NetTest, ListenerPreemptsTheMainTaskAndGivesItBack) {
  Marking m = net_.InitialMarking();
  EXPECT_EQ(net_.ActiveSkillPlaces(m), (std::vector<int>{P("listening"), P("localise")}));
  net_.Fire(m, T("heard"));
  EXPECT_TRUE(net_.IsSuspended(m, 0));
  EXPECT_EQ(net_.ActiveSkillPlaces(m), std::vector<int>{P("react")});
  // main is frozen: its leave condition no longer moves it
  const NetSignals left = SignalsFromNames(net_, {}, {}, {"localise_stereo"});
  EXPECT_TRUE(net_.Enabled(m, left).empty());
  net_.Fire(m, T("handled"));
  EXPECT_FALSE(net_.IsSuspended(m, 0));
  EXPECT_EQ(m[P("localise")], 1);  // the primary task resumes where it stopped
  EXPECT_EQ(net_.Enabled(m, left), (std::vector<int>{T("to_head"), T("to_hand")}));
}

TEST_F(NetTest, StructuralConflictsAndDeadEnds) {
  EXPECT_EQ(net_.StructuralConflicts(), (std::vector<int>{P("localise"), P("head")}));
  EXPECT_TRUE(net_.DeadEnds().empty());
}

TEST(NetAnalysisTest, APlaceWithoutWayToTheGoalIsADeadEnd) {
  const PetriNet net = LoadNetString(R"(net: trap
goal: done
places: [{name: start, tokens: 1}, trap, done]
transitions:
  - {name: ok, from: [start], to: [done]}
  - {name: fall, from: [start], to: [trap]}
)",
                                     "trap.yaml");
  EXPECT_EQ(net.DeadEnds(), std::vector<int>{net.PlaceIndex("trap")});
}

TEST(NetValidationTest, ANetWithoutMarkingIsAnErrorNotANetWithoutDeadEnds) {
  try {
    LoadNetString(
        "net: unmarked\ngoal: done\nplaces: [start, done]\n"
        "transitions:\n  - {name: go, from: [start], to: [done]}\n",
        "unmarked.yaml");
    FAIL() << "an unmarked net loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "unmarked.yaml");
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.key(), "places");
    EXPECT_NE(e.message().find("no place holds a token"), std::string::npos) << e.what();
  }
}

TEST(NetValidationTest, AGoalNoMarkedPlaceLeadsToIsAnError) {
  // the listener's goal is reachable from nothing: its place has no token and no arc leads there
  try {
    LoadNetString(R"(net: lost
processes:
  - {name: main, goal: done}
  - {name: listener, goal: heard}
places:
  - {name: start, tokens: 1}
  - done
  - {name: listening, process: listener}
  - {name: heard, process: listener}
transitions:
  - {name: go, from: [start], to: [done]}
  - {name: hear, from: [listening], to: [heard]}
)",
                  "lost.yaml");
    FAIL() << "a net with an unreachable goal loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "processes.listener.goal");
    EXPECT_NE(e.message().find("cannot be reached from the initial marking"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace kitchensim::control::petri
