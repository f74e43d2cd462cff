#pragma once

#include <string>
#include <vector>

namespace kitchensim::control::decision {

enum class DecisionPolicy {
  kLocal,   ///< max E*a among the enabled alternatives (eq. 8)
  kGlobal,  ///< first hop of the cheapest path to the goal, arcs into k weighted 1 - E_k a_k
};

const char* ToString(DecisionPolicy policy);

/// One alternative the decision unit compared.
struct Candidate {
  std::string transition;   ///< the transition to fire; empty for "stay in the current place"
  std::string target;       ///< the place it leads to (for "stay": the current place)
  double efficiency = 0.0;  ///< E of the target's skill (1 for a place without skill)
  double affinity = 0.0;    ///< a of the target's skill (1 for a place without skill)
  double utility = 0.0;     ///< E * a
  double path_cost = 0.0;   ///< global: cost of the path to the goal through it; local: NaN
};

/// One choice, with the numbers that made it: what the episode runner writes to events.csv.
struct DecisionRecord {
  double time_s = 0.0;
  DecisionPolicy policy = DecisionPolicy::kLocal;
  std::string place;  ///< the marked place the alternatives leave from
  std::vector<Candidate> candidates;
  int chosen = -1;  ///< index into candidates
  std::string reason;
  bool tie = false;      ///< the chosen candidate's score equals another's
  bool waiting = false;  ///< no alternative above E*a = 0: nothing fires

  bool fires() const { return chosen >= 0 && !candidates[chosen].transition.empty(); }
};

/// One line for a log: "local at approach_head: to_hand (approach_hand E*a=0.72) over stay
/// (approach_head E*a=0.64)".
std::string DescribeDecision(const DecisionRecord& record);

/// Column names and values for events.csv rows (time_s, policy, place, chosen, target, utility,
/// path_cost, compared, reason), formatted with common/csv.h.
std::vector<std::string> DecisionCsvHeader();
std::vector<std::string> DecisionCsvFields(const DecisionRecord& record);

}  // namespace kitchensim::control::decision
