#include "control/petri/net_loader.h"

#include <gtest/gtest.h>

#include <string>

#include "common/input_error.h"

namespace kitchensim::control::petri {
namespace {

const std::string kTasks = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/tasks/";

const char* kNet = R"(net: line
goal: done
places:
  - {name: start, skill: s, tokens: 1}
  - {name: middle, skill: m}
  - done
transitions:
  - {name: go, from: [start], to: [middle], guard: leave}
  - {name: finish, from: [middle], to: [done], guard: {event: bell}}
)";

InputError LoadError(const std::string& text) {
  try {
    LoadNetString(text, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return InputError("", 0, "", "");
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(NetLoaderTest, ReadsPlacesTransitionsGuardsAndMarking) {
  const PetriNet net = LoadNetString(kNet, "line.yaml");
  ASSERT_EQ(net.places().size(), 3u);
  EXPECT_EQ(net.places()[0].skill, "s");
  EXPECT_EQ(net.InitialMarking(), (Marking{1, 0, 0}));
  EXPECT_EQ(net.transitions()[1].guard.kind, GuardKind::kEvent);
  EXPECT_EQ(net.transitions()[1].guard.name, "bell");
  EXPECT_EQ(net.processes()[0].goal, 2);
}

TEST(NetLoaderTest, ShippedNetsLoad) {
  EXPECT_NO_THROW(LoadNetFile(kTasks + "case_study.yaml"));
  EXPECT_NO_THROW(LoadNetFile(kTasks + "global_vs_local.yaml"));
}

TEST(NetLoaderTest, ArcToAnUnknownPlaceNamesItsLine) {
  const InputError e = LoadError(Replace(kNet, "to: [done]", "to: [dome]"));
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_EQ(e.line(), 9);
  EXPECT_NE(e.message().find("dome"), std::string::npos);
}

TEST(NetLoaderTest, TransitionWithoutInputIsRejected) {
  const InputError e = LoadError(Replace(kNet, "from: [middle]", "from: []"));
  EXPECT_EQ(e.line(), 9);
  EXPECT_NE(e.message().find("input"), std::string::npos);
  EXPECT_THROW(LoadNetString(Replace(kNet, "from: [middle], ", ""), "bad.yaml"), InputError);
}

TEST(NetLoaderTest, UnreachableGoalIsRejected) {
  const InputError e = LoadError(Replace(kNet, "to: [done]", "to: [start]"));
  EXPECT_NE(e.message().find("cannot be reached"), std::string::npos);
  EXPECT_EQ(e.key(), "processes.main.goal");
}

TEST(NetLoaderTest, OtherMalformedFieldsAreInputErrors) {
  EXPECT_EQ(LoadError(Replace(kNet, "guard: leave", "guard: later")).key(), "transitions[0].guard");
  EXPECT_EQ(LoadError(Replace(kNet, "tokens: 1", "tokens: -1")).key(), "places[0].tokens");
  EXPECT_EQ(LoadError(Replace(kNet, "to: [done]", "to: [{place: done, weight: 0}]")).key(),
            "transitions[1].to[0].weight");
  EXPECT_EQ(LoadError(Replace(kNet, "guard: leave", "gaurd: leave")).key(), "transitions[0].gaurd");
  EXPECT_EQ(LoadError(Replace(kNet, "name: middle", "name: start")).line(), 5);
  EXPECT_EQ(LoadError(Replace(kNet, "goal: done", "goal: nowhere")).key(), "goal");
  EXPECT_EQ(LoadError(Replace(kNet, "guard: leave", "guard: leave, preempts: main")).key(),
            "transitions[0].preempts");
}

}  // namespace
}  // namespace kitchensim::control::petri
