#include "control/decision/decision_unit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <string>

#include "common/input_error.h"
#include "control/petri/net_loader.h"

namespace kitchensim::control::decision {
namespace {

using petri::Marking;
using petri::NetSignals;
using petri::PetriNet;

const std::string kSource = KITCHENSIM_SOURCE_DIR;

std::vector<PlaceScore> Scores(const PetriNet& net,
                               const std::vector<std::pair<std::string, double>>& utilities) {
  std::vector<PlaceScore> scores(net.places().size());
  for (const auto& [place, e] : utilities) scores.at(net.PlaceIndex(place)) = PlaceScore{e, 1.0};
  return scores;
}

// Runs the task: every tick, each marked skill whose utility is above 0 reaches its leave
// condition (a skill whose resources all fail, E = 0, cannot run and never finishes), the
// decision unit chooses and its choices fire. Returns the places visited, in order.
std::vector<std::string> Walk(const PetriNet& net, const std::vector<PlaceScore>& scores,
                              DecisionPolicy policy, Marking& marking) {
  DecisionUnit unit(net, DecisionOptions{policy, 0.0, 0.0});
  std::vector<std::string> visited{"start"};
  for (int tick = 0; tick < 10; ++tick) {
    std::set<std::string> left;
    for (std::size_t p = 0; p < net.places().size(); ++p) {
      if (marking[p] > 0 && scores[p].utility() > 0.0) left.insert(net.places()[p].skill);
    }
    const NetSignals signals = petri::SignalsFromNames(net, {}, {}, left);
    const DecisionStep step = unit.Decide(marking, signals, scores, 0.01 * tick);
    for (int t : step.fire) {
      net.Fire(marking, t);
      visited.push_back(net.places()[net.transitions()[t].outputs[0].place].name);
    }
    unit.OnFired(step.fire, 0.01 * tick);
  }
  return visited;
}

// Fig. 4: the first step of branch a looks better, but its next skill c has E = 0.
class GlobalVersusLocalTest : public ::testing::Test {
 protected:
  PetriNet net_ = petri::LoadNetFile(kSource + "/assets/tasks/global_vs_local.yaml");
  std::vector<PlaceScore> scores_ =
      Scores(net_, {{"start", 1.0}, {"a", 0.9}, {"b", 0.6}, {"c", 0.0}, {"d", 0.9}});
};

TEST_F(GlobalVersusLocalTest, LocalDecisionWalksIntoTheDeadEnd) {
  Marking m = net_.InitialMarking();
  EXPECT_EQ(Walk(net_, scores_, DecisionPolicy::kLocal, m),
            (std::vector<std::string>{"start", "a", "c"}));
  EXPECT_EQ(m[net_.PlaceIndex("goal")], 0);
  EXPECT_EQ(m[net_.PlaceIndex("c")], 1);  // stuck: c cannot run
}

TEST_F(GlobalVersusLocalTest, GlobalDecisionTakesTheBranchThatReachesTheGoal) {
  Marking m = net_.InitialMarking();
  EXPECT_EQ(Walk(net_, scores_, DecisionPolicy::kGlobal, m),
            (std::vector<std::string>{"start", "b", "d", "goal"}));
  EXPECT_EQ(m[net_.PlaceIndex("goal")], 1);
}

TEST_F(GlobalVersusLocalTest, DijkstraCostsAreTheSumsOfOneMinusUtility) {
  DecisionUnit unit(net_, {DecisionPolicy::kGlobal, 0.0, 0.0});
  const std::vector<double> cost = unit.CostToGoal(0, scores_);
  // arcs into c weigh 1 - 0 = 1, into d 0.1, into a 0.1, into b 0.4, into goal 0
  EXPECT_NEAR(cost[net_.PlaceIndex("c")], 0.0, 1e-12);
  EXPECT_NEAR(cost[net_.PlaceIndex("a")], 1.0, 1e-12);
  EXPECT_NEAR(cost[net_.PlaceIndex("b")], 0.1, 1e-12);
  EXPECT_NEAR(cost[net_.PlaceIndex("start")], 0.4 + 0.1, 1e-12);

  const NetSignals left = petri::SignalsFromNames(net_, {}, {}, {"start_skill"});
  const DecisionStep step = unit.Decide(net_.InitialMarking(), left, scores_, 0.0);
  ASSERT_EQ(step.records.size(), 1u);
  const DecisionRecord& r = step.records[0];
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_NEAR(r.candidates[0].path_cost, 0.1 + 1.0, 1e-12);  // to_a
  EXPECT_NEAR(r.candidates[1].path_cost, 0.4 + 0.1, 1e-12);  // to_b
  EXPECT_EQ(r.candidates[r.chosen].transition, "to_b");
}

// Localisation by sight or by touch, with a give-up exit from the first (scenario 09's net in
// small): the give-up reaches the goal at no cost, but the plan may count on it only while its
// condition holds. When it counted always, staying with touch looked dearer than switching
// back to a stereo camera with E = 0, because that place had the free exit.
const char* kGiveUp = R"(net: give_up
goal: done
places:
  - {name: sight, skill: localise_stereo, tokens: 1}
  - {name: touch, skill: localise_touch}
  - {name: grasp, skill: grasp_tactile}
  - done
transitions:
  - {name: to_touch, from: [sight], to: [touch], switch: true}
  - {name: to_sight, from: [touch], to: [sight], switch: true}
  - {name: seen, from: [sight], to: [grasp], guard: leave}
  - {name: felt, from: [touch], to: [grasp], guard: leave}
  - {name: grasped, from: [grasp], to: [done], guard: leave}
  - {name: given_up, from: [sight], to: [done], guard: {condition: object_not_found}}
)";

TEST(GlobalDecisionTest, AConditionGuardedExitIsAPathOnlyWhileItsConditionHolds) {
  const PetriNet net = petri::LoadNetString(kGiveUp, "give_up.yaml");
  DecisionUnit unit(net, {DecisionPolicy::kGlobal, 0.0, 0.0});
  // the stereo camera sees nothing (E = 0), touch works (E a = 0.583), the rest of the task
  // weighs 0.7 (E a = 0.3: in the case study, grasp, transport, place and retreat together)
  std::vector<PlaceScore> scores(net.places().size());
  scores[net.PlaceIndex("sight")] = {0.0, 1.0};
  scores[net.PlaceIndex("touch")] = {1.0, 0.583};
  scores[net.PlaceIndex("grasp")] = {0.3, 1.0};
  const int sight = net.PlaceIndex("sight");
  const int touch = net.PlaceIndex("touch");
  EXPECT_NEAR(unit.CostToGoal(0, scores)[sight], 0.0, 1e-12);  // every path counts
  const NetSignals none;
  EXPECT_NEAR(unit.CostToGoal(0, scores, &none)[sight], 0.7, 1e-12);  // seen, then the grasp
  const NetSignals given_up = petri::SignalsFromNames(net, {}, {"object_not_found"}, {});
  EXPECT_NEAR(unit.CostToGoal(0, scores, &given_up)[sight], 0.0, 1e-12);

  // on touch, staying (0.417 + 0.7) beats switching back to sight (1 + 0.7); with the give-up
  // counted, switching looked like 1 + 0
  Marking m = net.InitialMarking();
  m[sight] = 0;
  m[touch] = 1;
  const DecisionStep step = unit.Decide(m, none, scores, 1.0);
  EXPECT_TRUE(step.fire.empty());
}

// The approach of sec. 5.2: switch between head stereo and palm camera by utility.
const char* kApproach = R"(net: approach
goal: grasped
places:
  - {name: head, skill: approach_head_stereo, tokens: 1}
  - {name: hand, skill: approach_palm_camera}
  - grasped
transitions:
  - {name: head_to_hand, from: [head], to: [hand], switch: true}
  - {name: hand_to_head, from: [hand], to: [head], switch: true}
  - {name: reached_head, from: [head], to: [grasped], guard: leave}
  - {name: reached_hand, from: [hand], to: [grasped], guard: leave}
)";

std::vector<PlaceScore> ApproachScores(double e_head, double e_hand) {
  // case-study affinities: head stereo 0.8, palm camera 1
  return {PlaceScore{e_head, 0.8}, PlaceScore{e_hand, 1.0}, PlaceScore{}};
}

TEST(SwitchDecisionTest, LocalSwitchesOnlyWhenTheAlternativeHasHigherUtility) {
  const PetriNet net = petri::LoadNetString(kApproach, "approach.yaml");
  DecisionUnit unit(net, {});
  const Marking m = net.InitialMarking();
  // 0.8 * 1 against 1 * 0.5: stay with the head camera
  DecisionStep step = unit.Decide(m, {}, ApproachScores(1.0, 0.5), 0.0);
  EXPECT_TRUE(step.fire.empty());
  ASSERT_EQ(step.records.size(), 1u);
  EXPECT_FALSE(step.records[0].fires());
  // the palm camera comes into range: 0.9 > 0.8, switch
  step = unit.Decide(m, {}, ApproachScores(1.0, 0.9), 0.1);
  EXPECT_EQ(step.fire, std::vector<int>{net.TransitionIndex("head_to_hand")});
  // equal utilities: stay (no chattering on ties)
  step = unit.Decide(m, {}, ApproachScores(1.0, 0.8), 0.2);
  EXPECT_TRUE(step.fire.empty());
}

// A fixed-sensor baseline (the task file's head-only) excludes the palm camera's place: its
// switch never fires, however much better the palm camera looks, and staying remains.
TEST(SwitchDecisionTest, ASwitchIntoAnExcludedPlaceNeverFires) {
  const PetriNet net = petri::LoadNetString(kApproach, "approach.yaml");
  DecisionUnit unit(net, {});
  const Marking m = net.InitialMarking();
  std::vector<PlaceScore> scores = ApproachScores(0.2, 1.0);
  EXPECT_EQ(unit.Decide(m, {}, scores, 0.1).fire,
            std::vector<int>{net.TransitionIndex("head_to_hand")});
  scores[net.PlaceIndex("hand")].excluded = true;
  const DecisionStep step = unit.Decide(m, {}, scores, 0.2);
  EXPECT_TRUE(step.fire.empty());
  for (const DecisionRecord& r : step.records) EXPECT_FALSE(r.fires());
}

// The approach with a corrective move: an occlusion of the stereo camera enables the lateral
// move (a = 0.5), which competes with switching to the palm camera by E*a like any alternative.
const char* kCorrection = R"(net: correction
goal: grasped
places:
  - {name: head, skill: approach_head_stereo, tokens: 1}
  - {name: hand, skill: approach_palm_camera}
  - {name: lateral, skill: move_lateral}
  - grasped
transitions:
  - {name: reached_head, from: [head], to: [grasped], guard: leave}
  - {name: head_to_hand, from: [head], to: [hand], switch: true}
  - {name: occluded, from: [head], to: [lateral], guard: {condition: stereo_occluded}}
  - {name: cleared, from: [lateral], to: [head], guard: leave}
)";

std::vector<PlaceScore> CorrectionScores(double e_head, double e_hand) {
  return {PlaceScore{e_head, 0.8}, PlaceScore{e_hand, 1.0}, PlaceScore{1.0, 0.5}, PlaceScore{}};
}

TEST(SwitchDecisionTest, ACorrectiveMoveCompetesWithSwitchingByUtility) {
  const PetriNet net = petri::LoadNetString(kCorrection, "correction.yaml");
  const NetSignals occluded = petri::SignalsFromNames(net, {}, {"stereo_occluded"}, {});
  const int to_hand = net.TransitionIndex("head_to_hand");
  const int to_lateral = net.TransitionIndex("occluded");
  // the palm camera sees well (0.9 > 0.5): switch rather than correct
  DecisionUnit unit(net, {});
  DecisionStep step = unit.Decide(net.InitialMarking(), occluded, CorrectionScores(0.0, 0.9), 0.0);
  EXPECT_EQ(step.fire, std::vector<int>{to_hand});
  ASSERT_EQ(step.records.size(), 1u);
  // staying is no alternative while a guard demands leaving
  EXPECT_EQ(step.records[0].candidates.size(), 2u);
  // the palm camera sees poorly (0.3 < 0.5): correct
  step = unit.Decide(net.InitialMarking(), occluded, CorrectionScores(0.0, 0.3), 0.0);
  EXPECT_EQ(step.fire, std::vector<int>{to_lateral});
}

TEST(SwitchDecisionTest, AnAlternativeAtZeroIsNeverStartedAndTheUnitWaits) {
  const char* kStart = R"(net: start
goal: grasped
places:
  - {name: look, skill: localise_stereo, tokens: 1}
  - {name: head, skill: approach_head_stereo}
  - {name: hand, skill: approach_palm_camera}
  - grasped
transitions:
  - {name: to_head, from: [look], to: [head], guard: leave}
  - {name: to_hand, from: [look], to: [hand], guard: leave}
  - {name: head_done, from: [head], to: [grasped], guard: leave}
  - {name: hand_done, from: [hand], to: [grasped], guard: leave}
)";
  const PetriNet start = petri::LoadNetString(kStart, "start.yaml");
  const NetSignals left = petri::SignalsFromNames(start, {}, {}, {"localise_stereo"});
  DecisionUnit unit(start, {});
  std::vector<PlaceScore> scores = {PlaceScore{1.0, 1.0}, PlaceScore{0.0, 0.8},
                                    PlaceScore{0.0, 1.0}, PlaceScore{}};
  DecisionStep step = unit.Decide(start.InitialMarking(), left, scores, 0.0);
  EXPECT_TRUE(step.fire.empty());
  ASSERT_EQ(step.records.size(), 1u);
  EXPECT_TRUE(step.records[0].waiting);
  EXPECT_NE(DescribeDecision(step.records[0]).find("waiting"), std::string::npos);
  // the stereo camera sees: its approach starts
  scores[1].efficiency = 0.5;
  step = unit.Decide(start.InitialMarking(), left, scores, 0.1);
  EXPECT_EQ(step.fire, std::vector<int>{start.TransitionIndex("to_head")});
  EXPECT_FALSE(step.records[0].waiting);
}

// Where the net says a way needs its skill's E*a (needs_utility), a lone way on into a skill at
// E*a = 0 is not taken either (the assembly's insert with the cell's cameras dark); without it,
// and into a place without a skill (the goal), the net's one way on always fires.
TEST(SwitchDecisionTest, ALoneWayIntoASkillAtZeroWaitsToo) {
  const char* kLone = R"(net: lone
goal: placed
places:
  - {name: carry, skill: transport, tokens: 1}
  - {name: insert, skill: place_with_contact}
  - placed
transitions:
  - {name: arrived, from: [carry], to: [insert], guard: leave, needs_utility: true}
  - {name: done, from: [insert], to: [placed], guard: leave, needs_utility: true}
)";
  const PetriNet net = petri::LoadNetString(kLone, "lone.yaml");
  const NetSignals arrived = petri::SignalsFromNames(net, {}, {}, {"transport"});
  for (const DecisionPolicy policy : {DecisionPolicy::kLocal, DecisionPolicy::kGlobal}) {
    DecisionUnit unit(net, {.policy = policy});
    std::vector<PlaceScore> scores = {PlaceScore{}, PlaceScore{0.0, 1.0}, PlaceScore{}};
    DecisionStep step = unit.Decide(net.InitialMarking(), arrived, scores, 0.0);
    EXPECT_TRUE(step.fire.empty());
    ASSERT_EQ(step.records.size(), 1u);
    EXPECT_TRUE(step.records[0].waiting);
    // the insert's cameras see again: the net's one way on fires, with no decision to record
    scores[1].efficiency = 0.3;
    step = unit.Decide(net.InitialMarking(), arrived, scores, 0.1);
    EXPECT_EQ(step.fire, std::vector<int>{net.TransitionIndex("arrived")});
    EXPECT_TRUE(step.records.empty());
  }
  // without needs_utility the net's way on fires at E*a = 0 (a search starts seeing nothing)
  {
    std::string plain = kLone;
    for (std::size_t at; (at = plain.find(", needs_utility: true")) != std::string::npos;) {
      plain.erase(at, std::string(", needs_utility: true").size());
    }
    const PetriNet other = petri::LoadNetString(plain, "plain.yaml");
    DecisionUnit unit(other, {});
    const DecisionStep step = unit.Decide(other.InitialMarking(), arrived,
                                          {PlaceScore{}, PlaceScore{0.0, 1.0}, PlaceScore{}}, 0.0);
    EXPECT_EQ(step.fire, std::vector<int>{other.TransitionIndex("arrived")});
  }
  // into the goal: fires whatever the scores
  Marking at_insert(net.places().size(), 0);
  at_insert[net.PlaceIndex("insert")] = 1;
  const NetSignals done = petri::SignalsFromNames(net, {}, {}, {"place_with_contact"});
  DecisionUnit unit(net, {});
  const DecisionStep step =
      unit.Decide(at_insert, done, {PlaceScore{}, PlaceScore{0.0, 1.0}, PlaceScore{}}, 0.0);
  EXPECT_EQ(step.fire, std::vector<int>{net.TransitionIndex("done")});
}

TEST(SwitchDecisionTest, TiesAreRecordedAndGoToStayingThenToNetOrder) {
  const PetriNet net = petri::LoadNetString(kCorrection, "correction.yaml");
  DecisionUnit unit(net, {});
  // the goal reached (grasped scores 1) and the palm camera at E*a = 1: a tie, the first wins
  const NetSignals left = petri::SignalsFromNames(net, {}, {}, {"approach_head_stereo"});
  const DecisionStep step =
      unit.Decide(net.InitialMarking(), left, CorrectionScores(1.0, 1.0), 0.0);
  EXPECT_EQ(step.fire, std::vector<int>{net.TransitionIndex("reached_head")});
  ASSERT_EQ(step.records.size(), 1u);
  EXPECT_TRUE(step.records[0].tie);
  EXPECT_NE(step.records[0].reason.find("tie"), std::string::npos);
}

TEST(SwitchDecisionTest, APriorityTheNetStatesAndInhibitorArcsOverruleUtility) {
  const std::string prioritised =
      std::string(kCorrection)
          .replace(std::string(kCorrection).find("guard: {condition: stereo_occluded}}"),
                   std::string("guard: {condition: stereo_occluded}}").size(),
                   "guard: {condition: stereo_occluded}, priority: 1}");
  const PetriNet net = petri::LoadNetString(prioritised, "prioritised.yaml");
  const NetSignals occluded = petri::SignalsFromNames(net, {}, {"stereo_occluded"}, {});
  DecisionUnit unit(net, {});
  // the palm camera's 0.9 would win, but the net gives the correction priority
  const DecisionStep step =
      unit.Decide(net.InitialMarking(), occluded, CorrectionScores(0.0, 0.9), 0.0);
  EXPECT_EQ(step.fire, std::vector<int>{net.TransitionIndex("occluded")});
  // an inhibitor arc from the hand place: the head may not switch while a token is there
  const std::string inhibited = std::string(kApproach).replace(
      std::string(kApproach).find("{name: head_to_hand, from: [head], to: [hand], "
                                  "switch: true}"),
      std::string("{name: head_to_hand, from: [head], to: [hand], switch: true}").size(),
      "{name: head_to_hand, from: [head], to: [hand], switch: true, "
      "inhibitors: [grasped]}");
  const PetriNet inhibited_net = petri::LoadNetString(inhibited, "inhibited.yaml");
  Marking m = inhibited_net.InitialMarking();
  EXPECT_TRUE(inhibited_net.IsTokenEnabled(m, inhibited_net.TransitionIndex("head_to_hand")));
  m[inhibited_net.PlaceIndex("grasped")] = 1;
  EXPECT_FALSE(inhibited_net.IsTokenEnabled(m, inhibited_net.TransitionIndex("head_to_hand")));
}

TEST(SwitchDecisionTest, GlobalSwitchComparesTheCostOfStayingWithTheCostOfSwitching) {
  const PetriNet net = petri::LoadNetString(kApproach, "approach.yaml");
  DecisionUnit unit(net, {DecisionPolicy::kGlobal, 0.0, 0.0});
  const DecisionStep step = unit.Decide(net.InitialMarking(), {}, ApproachScores(1.0, 0.9), 0.0);
  ASSERT_EQ(step.records.size(), 1u);
  const DecisionRecord& r = step.records[0];
  // stay: w(head) = 1 - 0.8 = 0.2 plus 0 to the goal; switch: w(hand) = 0.1 plus 0
  EXPECT_NEAR(r.candidates[1].path_cost, 0.2, 1e-12);
  EXPECT_NEAR(r.candidates[0].path_cost, 0.1, 1e-12);
  EXPECT_EQ(step.fire, std::vector<int>{net.TransitionIndex("head_to_hand")});
}

TEST(SwitchDecisionTest, HysteresisAndDwellTimeHoldBackASwitch) {
  const PetriNet net = petri::LoadNetString(kApproach, "approach.yaml");
  const Marking m = net.InitialMarking();
  DecisionUnit hysteresis(net, {DecisionPolicy::kLocal, 0.0, 0.15});
  // 0.9 - 0.8 = 0.1 is within the 0.15 margin; 1.0 - 0.8 = 0.2 is not
  EXPECT_TRUE(hysteresis.Decide(m, {}, ApproachScores(1.0, 0.9), 0.0).fire.empty());
  EXPECT_EQ(hysteresis.Decide(m, {}, ApproachScores(1.0, 1.0), 0.0).fire.size(), 1u);

  DecisionUnit dwell(net, {DecisionPolicy::kLocal, 1.0, 0.0});
  const DecisionStep early = dwell.Decide(m, {}, ApproachScores(1.0, 1.0), 0.5);
  // a switch held back by its dwell time is no alternative yet: nothing to decide, nothing logged
  EXPECT_TRUE(early.fire.empty());
  EXPECT_TRUE(early.records.empty());
  EXPECT_EQ(dwell.Decide(m, {}, ApproachScores(1.0, 1.0), 1.5).fire.size(), 1u);
}

TEST(DecisionPipelineTest, ShippedSkillsDriveTheApproachSwitch) {
  const SkillLibrary library = SkillLibrary::LoadDirectory(kSource + "/assets/skills");
  const PetriNet net = petri::LoadNetString(kApproach, "approach.yaml");
  const std::vector<int> skill_of_place = BindSkills(net, library);
  SkillState state(library);
  DecisionUnit unit(net, {});
  const auto camera = [](double noise_m) {
    return ResourceReading{true, true, {{"illumination", 0.8}, {"noise", noise_m}, {"range", 0.5}}};
  };
  ResourceReadings readings{{"arm", {true, true, {}}},
                            {"head_stereo_camera", camera(0.001)},  // q = 1:   E*a = 0.8
                            {"palm_camera", camera(0.0095)}};       // q = 0.5: E*a = 0.5
  const Marking m = net.InitialMarking();
  EXPECT_TRUE(
      unit.Decide(m, {}, ScorePlaces(skill_of_place, state.Evaluate(readings)), 0.0).fire.empty());
  readings["palm_camera"] = camera(0.001);  // E*a = 1 > 0.8
  const DecisionStep step =
      unit.Decide(m, {}, ScorePlaces(skill_of_place, state.Evaluate(readings)), 0.01);
  EXPECT_EQ(step.fire, std::vector<int>{net.TransitionIndex("head_to_hand")});
  EXPECT_NEAR(step.records[0].candidates[0].utility, 1.0, 1e-12);
  EXPECT_NEAR(step.records[0].candidates[1].utility, 0.8, 1e-12);
}

TEST(PreemptionTest, TheMainStepFiresBeforeTheListenerTakesThePermit) {
  const PetriNet net = petri::LoadNetFile(kSource + "/assets/tasks/case_study.yaml");
  DecisionUnit unit(net, {});
  Marking m = net.InitialMarking();
  // in the same tick the localisation finishes and an impact is heard
  const NetSignals signals = petri::SignalsFromNames(net, {"sound"}, {}, {"localise_stereo"});
  std::vector<PlaceScore> scores(net.places().size());
  scores[net.PlaceIndex("approach_head")] = {1.0, 0.8};
  scores[net.PlaceIndex("approach_hand")] = {0.5, 1.0};
  const DecisionStep step = unit.Decide(m, signals, scores, 0.0);
  ASSERT_EQ(step.fire.size(), 2u);
  EXPECT_EQ(step.fire[0], net.TransitionIndex("located_head"));  // 0.8 > 0.5
  EXPECT_EQ(step.fire[1], net.TransitionIndex("sound_heard"));
  for (int t : step.fire) net.Fire(m, t);
  EXPECT_EQ(net.ActiveSkillPlaces(m), std::vector<int>{net.PlaceIndex("classify_sound")});
  EXPECT_EQ(m[net.PlaceIndex("approach_head")], 1);  // where the main task will resume
}

TEST(BindSkillsTest, APlaceNamingAnUnknownSkillIsAnInputError) {
  const SkillLibrary library = SkillLibrary::LoadDirectory(kSource + "/assets/skills");
  const PetriNet net = petri::LoadNetFile(kSource + "/assets/tasks/global_vs_local.yaml");
  try {
    BindSkills(net, library);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "places.start.skill");
    EXPECT_GT(e.line(), 0);
  }
}

// Render on demand rests on this: a place ReadPlaces() leaves out cannot change a decision. At
// every marking the tests' nets reach, scores of the unread places are scrambled and the unit
// must decide exactly as with the true scores (the same transitions, the same records), for
// every guard signal.
void ExpectUnreadPlacesDoNotMatter(const PetriNet& net, DecisionPolicy policy) {
  std::vector<Marking> markings{net.InitialMarking()};
  for (std::size_t k = 0; k < markings.size() && markings.size() < 64; ++k) {
    for (int t = 0; t < static_cast<int>(net.transitions().size()); ++t) {
      if (!net.IsTokenEnabled(markings[k], t)) continue;
      Marking next = markings[k];
      net.Fire(next, t);
      if (std::find(markings.begin(), markings.end(), next) == markings.end()) {
        markings.push_back(next);
      }
    }
  }
  std::vector<PlaceScore> scores(net.places().size());
  for (std::size_t p = 0; p < scores.size(); ++p) scores[p] = {0.1 + 0.13 * p, 0.9};
  std::vector<NetSignals> all_signals(2);
  all_signals[1].guard_holds.assign(net.transitions().size(), 1);
  int unread_seen = 0;
  for (const Marking& m : markings) {
    for (const NetSignals& signals : all_signals) {
      DecisionUnit unit(net, DecisionOptions{policy, 0.0, 0.0});
      const std::vector<char> read = unit.ReadPlaces(m);
      std::vector<PlaceScore> scrambled = scores;
      for (std::size_t p = 0; p < read.size(); ++p) {
        if (!read[p]) {
          scrambled[p] = {1.0 - scores[p].efficiency, 0.5};
          ++unread_seen;
        }
      }
      const DecisionStep a = unit.Decide(m, signals, scores, 1.0);
      DecisionUnit other(net, DecisionOptions{policy, 0.0, 0.0});
      const DecisionStep b = other.Decide(m, signals, scrambled, 1.0);
      EXPECT_EQ(a.fire, b.fire);
      ASSERT_EQ(a.records.size(), b.records.size());
      for (std::size_t r = 0; r < a.records.size(); ++r) {
        EXPECT_EQ(DecisionCsvFields(a.records[r]), DecisionCsvFields(b.records[r]));
      }
    }
  }
  // the local unit has places no decision reads at some marking (the global one reads every
  // place whenever it decides)
  if (policy == DecisionPolicy::kLocal) {
    EXPECT_GT(unread_seen, 0);
  }
}

TEST(ReadPlacesTest, APlaceNoDecisionReadsCannotChangeOneLocal) {
  ExpectUnreadPlacesDoNotMatter(petri::LoadNetString(kApproach, "approach.yaml"),
                                DecisionPolicy::kLocal);
  ExpectUnreadPlacesDoNotMatter(petri::LoadNetFile(kSource + "/assets/tasks/global_vs_local.yaml"),
                                DecisionPolicy::kLocal);
}

TEST(ReadPlacesTest, APlaceNoDecisionReadsCannotChangeOneGlobal) {
  ExpectUnreadPlacesDoNotMatter(petri::LoadNetString(kGiveUp, "give_up.yaml"),
                                DecisionPolicy::kGlobal);
  ExpectUnreadPlacesDoNotMatter(petri::LoadNetFile(kSource + "/assets/tasks/global_vs_local.yaml"),
                                DecisionPolicy::kGlobal);
}

TEST(ReadPlacesTest, TheInactiveAlternativeOfASwitchIsRead) {
  const PetriNet net = petri::LoadNetString(kApproach, "approach.yaml");
  const DecisionUnit unit(net, {});
  const std::vector<char> read = unit.ReadPlaces(net.InitialMarking());
  EXPECT_TRUE(read[net.PlaceIndex("head")]);  // staying
  EXPECT_TRUE(read[net.PlaceIndex("hand")]);  // the alternative whose E*a is compared
}

}  // namespace
}  // namespace kitchensim::control::decision
