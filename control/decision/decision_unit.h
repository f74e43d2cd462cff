#pragma once

#include <vector>

#include "control/decision/decision_record.h"
#include "control/petri/net.h"
#include "control/skills/skill_library.h"
#include "control/skills/skill_state.h"

namespace kitchensim::control::decision {

/// E and a of the skill a place stands for; a place without a skill needs no resources and
/// scores 1, 1 (arc weight 0 in the global decision).
struct PlaceScore {
  double efficiency = 1.0;
  double affinity = 1.0;
  /// A policy rules the place out (a fixed-sensor baseline and a skill that needs the other
  /// sensor): a transition into it is never chosen while another alternative remains.
  bool excluded = false;
  double utility() const { return efficiency * affinity; }
};

struct DecisionOptions {
  DecisionPolicy policy = DecisionPolicy::kLocal;
  /// Optional switches are not taken before the current place has been held this long [s].
  /// Off (0) by default: the paper switches on pure utility.
  double min_dwell_s = 0.0;
  /// An optional switch must beat staying by this margin: in E*a for the local policy, in path
  /// cost for the global one. Off (0) by default for the same reason.
  double hysteresis = 0.0;
};

/// The transitions to fire this tick and the record of each choice.
struct DecisionStep {
  /// Transition indices, pairwise free of conflict, in the order to fire them (net order, with
  /// preemptions after the steps of the process they suspend).
  std::vector<int> fire;
  std::vector<DecisionRecord> records;  ///< one per group of competing alternatives
};

/// The library index of each place's skill (-1 for places without a skill).
/// @throws InputError (net file, place line) when a place names a skill the library lacks.
std::vector<int> BindSkills(const petri::PetriNet& net, const SkillLibrary& library);

/// Place scores from this tick's skill utilities. @param skill_of_place from BindSkills().
/// @param utilities indexed like the library (SkillState::Evaluate()).
std::vector<PlaceScore> ScorePlaces(const std::vector<int>& skill_of_place,
                                    const std::vector<SkillUtility>& utilities);

/// The decision unit of sec. 4.1: every tick it resolves the conflicts of the net. Per-episode
/// state (the time each place was entered, for the dwell time); the net must outlive it.
///
/// Enabled transitions are grouped by the tokens they compete for; every conflict is resolved
/// by E*a, whatever the transitions' guards (a corrective move competes with switching to the
/// other camera as an equal):
/// - only the group's highest-priority transitions compete (a fixed priority the net states);
/// - an optional switch competes once its place has been held for its min_dwell_s;
/// - a policy's excluded places: a switch into one never competes, another way into one drops
///   out while another remains (a fixed-sensor baseline never switches to the sensor it lacks);
/// - when every alternative is an optional switch, staying in the current place is one more;
///   a guard that demands leaving (a goal, an occlusion, a sound) leaves staying out;
/// - one alternative and no staying: it fires (there is nothing to decide);
/// - an alternative with E*a = 0 is never started; when none is above 0 the unit waits (a record
///   with `waiting`) until one rises.
/// "Best" is:
/// - local: the highest E*a of the place the transition leads to (eq. 8);
/// - global: the lowest cost of the path from the transition to the process goal, where the
///   arc entering place k weighs 1 - E_k a_k (Dijkstra on the place graph, sec. 4.1, Fig. 4);
///   a fork costs as much as its dearest branch. Staying costs the current place's own weight
///   plus the cheapest continuation that does not switch.
/// Ties go to staying, then to the first transition in net order, so decisions are
/// deterministic; the record says it was a tie.
class DecisionUnit {
 public:
  DecisionUnit(const petri::PetriNet& net, DecisionOptions options);

  /// @param scores per place (ScorePlaces()).
  /// @param time_s the tick's time, for the dwell time and the records.
  DecisionStep Decide(const petri::Marking& marking, const petri::NetSignals& signals,
                      const std::vector<PlaceScore>& scores, double time_s);

  /// Tells the unit which transitions fired (the runner may fire others, e.g. in tests) so that
  /// entry times stay right. Decide() does not fire anything itself.
  void OnFired(const std::vector<int>& transitions, double time_s);

  /// Dijkstra towards the goal of `process`: the cost of the cheapest path from every place,
  /// infinity where the goal cannot be reached. Exposed for tests and traces.
  /// @param signals when given, a transition guarded by a condition is a path only while its
  ///        condition holds: the plan does not count on an exception (an occlusion, an object
  ///        given up) to reach the goal. Decide() passes the tick's signals.
  std::vector<double> CostToGoal(int process, const std::vector<PlaceScore>& scores,
                                 const petri::NetSignals* signals = nullptr) const;

  /// The places whose scores the next Decide() at `marking` may read, whatever the guards
  /// then hold (per place, 1 or 0): every token-enabled transition's task input (staying) and
  /// task outputs (its alternatives, the inactive ones included, and a lone transition's target,
  /// whose skill moves in the tick it is entered); for the global policy, while token-enabled
  /// transitions compete or an optional switch is token-enabled, every place (the path costs to
  /// the goal may cross any). What is not here cannot change a decision: the sense stage need
  /// not measure for it.
  std::vector<char> ReadPlaces(const petri::Marking& marking) const;

  const DecisionOptions& options() const { return options_; }
  const petri::PetriNet& net() const { return *net_; }

 private:
  std::vector<int> Alternatives(const std::vector<int>& group,
                                const std::vector<PlaceScore>& scores, double time_s) const;
  /// The best candidate's index (-1: waiting); fills the record's reason, tie and chosen.
  int Choose(DecisionRecord& record, int stay) const;

  const petri::PetriNet* net_;
  DecisionOptions options_;
  std::vector<double> entered_s_;  // per place: when it last received a token
};

}  // namespace kitchensim::control::decision
