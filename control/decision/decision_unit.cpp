#include "control/decision/decision_unit.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <set>
#include <utility>

#include "common/input_error.h"

namespace kitchensim::control::decision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool IsPermit(const petri::PetriNet& net, int place) {
  for (const petri::Process& p : net.processes()) {
    if (p.permit == place) return true;
  }
  return false;
}

// The first input place that carries task state (not a permit).
int TaskInput(const petri::PetriNet& net, int transition) {
  for (const petri::Arc& a : net.transitions()[transition].inputs) {
    if (!IsPermit(net, a.place)) return a.place;
  }
  return -1;
}

bool IsMandatory(const petri::Transition& t) { return !t.optional_switch; }

// A preemption: it takes a permit and does not put it back.
bool TakesPermit(const petri::PetriNet& net, int transition) {
  const petri::Transition& t = net.transitions()[transition];
  for (const petri::Arc& in : t.inputs) {
    if (!IsPermit(net, in.place)) continue;
    const bool returned = std::any_of(t.outputs.begin(), t.outputs.end(),
                                      [&](const petri::Arc& out) { return out.place == in.place; });
    if (!returned) return true;
  }
  return false;
}

}  // namespace

std::vector<int> BindSkills(const petri::PetriNet& net, const SkillLibrary& library) {
  std::vector<int> out;
  for (const petri::Place& place : net.places()) {
    if (place.skill.empty()) {
      out.push_back(-1);
      continue;
    }
    const int index = library.IndexOf(place.skill);
    if (index < 0) {
      throw InputError(net.file(), place.line, "places." + place.name + ".skill",
                       "unknown skill '" + place.skill + "' (not in the skill library)");
    }
    out.push_back(index);
  }
  return out;
}

std::vector<PlaceScore> ScorePlaces(const std::vector<int>& skill_of_place,
                                    const std::vector<SkillUtility>& utilities) {
  std::vector<PlaceScore> scores(skill_of_place.size());
  for (std::size_t p = 0; p < skill_of_place.size(); ++p) {
    if (skill_of_place[p] < 0) continue;
    const SkillUtility& u = utilities.at(skill_of_place[p]);
    scores[p] = PlaceScore{u.efficiency, u.affinity};
  }
  return scores;
}

DecisionUnit::DecisionUnit(const petri::PetriNet& net, DecisionOptions options)
    : net_(&net), options_(options), entered_s_(net.places().size(), 0.0) {}

std::vector<double> DecisionUnit::CostToGoal(int process, const std::vector<PlaceScore>& scores,
                                             const petri::NetSignals* signals) const {
  // Dijkstra backwards from the goal: cost(p) = min over edges p -> q of w(q) + cost(q), with
  // w(q) = 1 - E_q a_q, never negative because E and a lie in [0, 1]
  const std::size_t n = net_->places().size();
  std::vector<std::vector<std::pair<int, double>>> predecessors(n);
  for (std::size_t p = 0; p < n; ++p) {
    for (const auto& edge : net_->successors()[p]) {
      const petri::Guard& guard = net_->transitions()[edge.transition].guard;
      if (signals && guard.kind == petri::GuardKind::kCondition &&
          !signals->holds(edge.transition)) {
        continue;
      }
      const double w = std::max(0.0, 1.0 - scores.at(edge.to).utility());
      predecessors[edge.to].emplace_back(static_cast<int>(p), w);
    }
  }
  std::vector<double> cost(n, kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  const int goal = net_->processes().at(process).goal;
  cost[goal] = 0.0;
  queue.emplace(0.0, goal);
  while (!queue.empty()) {
    const auto [c, q] = queue.top();
    queue.pop();
    if (c > cost[q]) continue;
    for (const auto& [p, w] : predecessors[q]) {
      if (c + w < cost[p]) {
        cost[p] = c + w;
        queue.emplace(cost[p], p);
      }
    }
  }
  return cost;
}

std::vector<char> DecisionUnit::ReadPlaces(const petri::Marking& marking) const {
  const petri::PetriNet& net = *net_;
  std::vector<int> token_enabled;
  for (int t = 0; t < static_cast<int>(net.transitions().size()); ++t) {
    if (net.IsTokenEnabled(marking, t)) token_enabled.push_back(t);
  }
  // a decision is made only for competing transitions or an optional switch (a lone transition
  // fires whatever its score); competitors among the enabled ones compete among the
  // token-enabled ones too, whatever the guards then hold
  bool decides = std::any_of(token_enabled.begin(), token_enabled.end(),
                             [&](int t) { return net.transitions()[t].optional_switch; });
  for (const auto& group : net.Conflicts(marking, token_enabled)) decides |= group.size() > 1;
  // global: the path costs to a goal weigh every place a path may cross
  if (decides && options_.policy == DecisionPolicy::kGlobal) {
    return std::vector<char>(net.places().size(), 1);
  }
  // staying, and the alternatives (a lone transition's target too: its skill moves this tick)
  std::vector<char> read(net.places().size(), 0);
  for (const int t : token_enabled) {
    const int from = TaskInput(net, t);
    if (from >= 0) read[from] = 1;
    for (const petri::Arc& out : net.transitions()[t].outputs) {
      if (!IsPermit(net, out.place)) read[out.place] = 1;
    }
  }
  return read;
}

// The alternatives of one group that the decision compares: the highest priority's, optional
// switches only once their place has been held for their dwell time, never a switch into a place
// a policy excludes, and no other way into one while another remains.
std::vector<int> DecisionUnit::Alternatives(const std::vector<int>& group,
                                            const std::vector<PlaceScore>& scores,
                                            double time_s) const {
  const petri::PetriNet& net = *net_;
  int top = std::numeric_limits<int>::min();
  for (int t : group) top = std::max(top, net.transitions()[t].priority);
  std::vector<int> choices;
  for (int t : group) {
    const petri::Transition& tr = net.transitions()[t];
    if (tr.priority != top) continue;
    if (tr.optional_switch) {
      const int from = TaskInput(net, t);
      const double dwell = std::max(tr.min_dwell_s, options_.min_dwell_s);
      if (from >= 0 && time_s - entered_s_[from] < dwell) continue;
    }
    choices.push_back(t);
  }
  const auto excluded = [&](int t) {
    for (const petri::Arc& out : net.transitions()[t].outputs) {
      if (!IsPermit(net, out.place) && scores.at(out.place).excluded) return true;
    }
    return false;
  };
  // a switch into an excluded place never competes (staying remains); a way on that the net
  // demands drops out while another remains
  choices.erase(
      std::remove_if(choices.begin(), choices.end(),
                     [&](int t) { return net.transitions()[t].optional_switch && excluded(t); }),
      choices.end());
  if (std::any_of(choices.begin(), choices.end(), [&](int t) { return !excluded(t); })) {
    choices.erase(std::remove_if(choices.begin(), choices.end(), excluded), choices.end());
  }
  return choices;
}

namespace {

// The candidates of the decisions of one tick: what taking a transition or staying scores,
// E, a and E*a of the place it leads to and, for the global policy, the path cost to the goal
// (each process's costs computed once per tick).
class CandidateBuilder {
 public:
  CandidateBuilder(const DecisionUnit& unit, const std::vector<PlaceScore>& scores,
                   const petri::NetSignals& signals)
      : unit_(unit),
        net_(unit.net()),
        scores_(scores),
        signals_(signals),
        global_(unit.options().policy == DecisionPolicy::kGlobal),
        costs_(net_.processes().size()) {}

  // a transition leads as far as its weakest branch
  Candidate For(int t) {
    Candidate c;
    c.transition = net_.transitions()[t].name;
    c.efficiency = c.affinity = c.utility = kInf;
    c.path_cost = global_ ? -kInf : kNaN;
    for (const petri::Arc& out : net_.transitions()[t].outputs) {
      if (IsPermit(net_, out.place)) continue;
      const PlaceScore& s = scores_.at(out.place);
      if (s.utility() < c.utility) {
        c.target = net_.places()[out.place].name;
        c.efficiency = s.efficiency;
        c.affinity = s.affinity;
        c.utility = s.utility();
      }
      if (global_) c.path_cost = std::max(c.path_cost, Weight(out.place) + CostToGoal(out.place));
    }
    if (c.target.empty()) {  // no task output: it leads nowhere
      c.efficiency = c.affinity = c.utility = 0.0;
      if (global_) c.path_cost = kInf;
    }
    return c;
  }

  // staying: the current place's own score; globally its weight plus its cheapest continuation
  // that does not switch
  Candidate Stay(int current) {
    Candidate c;
    c.target = net_.places()[current].name;
    c.efficiency = scores_.at(current).efficiency;
    c.affinity = scores_.at(current).affinity;
    c.utility = scores_.at(current).utility();
    c.path_cost = kNaN;
    if (global_) {
      double continuation = kInf;
      for (std::size_t t = 0; t < net_.transitions().size(); ++t) {
        const petri::Transition& tr = net_.transitions()[t];
        if (tr.optional_switch || TaskInput(net_, static_cast<int>(t)) != current) continue;
        continuation = std::min(continuation, For(static_cast<int>(t)).path_cost);
      }
      if (continuation == kInf) continuation = CostToGoal(current);
      c.path_cost = Weight(current) + continuation;
    }
    return c;
  }

 private:
  double Weight(int place) const { return std::max(0.0, 1.0 - scores_.at(place).utility()); }
  double CostToGoal(int place) {
    std::vector<double>& c = costs_[net_.places()[place].process];
    if (c.empty()) c = unit_.CostToGoal(net_.places()[place].process, scores_, &signals_);
    return c[place];
  }

  const DecisionUnit& unit_;
  const petri::PetriNet& net_;
  const std::vector<PlaceScore>& scores_;
  const petri::NetSignals& signals_;
  bool global_;
  std::vector<std::vector<double>> costs_;
};

}  // namespace

DecisionStep DecisionUnit::Decide(const petri::Marking& marking, const petri::NetSignals& signals,
                                  const std::vector<PlaceScore>& scores, double time_s) {
  const petri::PetriNet& net = *net_;
  DecisionStep step;
  const std::vector<int> enabled = net.Enabled(marking, signals);
  if (enabled.empty()) return step;

  // groups of competing transitions; the rest stand alone
  std::vector<std::vector<int>> groups = net.Conflicts(marking, enabled);
  std::set<int> grouped;
  for (const auto& g : groups) grouped.insert(g.begin(), g.end());
  for (int t : enabled) {
    if (!grouped.count(t)) groups.push_back({t});
  }
  std::sort(groups.begin(), groups.end());

  CandidateBuilder candidates(*this, scores, signals);
  for (const std::vector<int>& group : groups) {
    const std::vector<int> choices = Alternatives(group, scores, time_s);
    if (choices.empty()) continue;
    const bool only_switches = std::none_of(
        choices.begin(), choices.end(), [&](int t) { return IsMandatory(net.transitions()[t]); });
    const int current = TaskInput(net, choices.front());
    DecisionRecord record;
    record.time_s = time_s;
    record.policy = options_.policy;
    record.place = current >= 0 ? net.places()[current].name : std::string();
    for (int t : choices) record.candidates.push_back(candidates.For(t));
    // one way on and no choice to stay: the net decides, not the unit, unless the net says the
    // way needs its skill's E*a > 0 and it is 0 (the record says why the task waits)
    if (choices.size() == 1 && !only_switches) {
      const Candidate& only = record.candidates.front();
      if (!net.transitions()[choices.front()].needs_utility || only.target.empty() ||
          only.utility > 0.0) {
        step.fire.push_back(choices.front());
        continue;
      }
    }
    // staying is an alternative only when every alternative is optional: a guard that demands
    // leaving (the skill's goal, an occlusion, a sound) leaves staying out
    const int stay =
        only_switches && current >= 0 ? static_cast<int>(record.candidates.size()) : -1;
    if (stay >= 0) record.candidates.push_back(candidates.Stay(current));
    const int best = Choose(record, stay);
    if (best >= 0 && best != stay) step.fire.push_back(choices[best]);
    step.records.push_back(std::move(record));
  }
  // net order, except that a preemption fires after the steps of the process it suspends, which
  // still read that process's permit
  std::sort(step.fire.begin(), step.fire.end());
  std::stable_partition(step.fire.begin(), step.fire.end(),
                        [&](int t) { return !TakesPermit(net, t); });
  return step;
}

int DecisionUnit::Choose(DecisionRecord& record, int stay) const {
  const bool global = options_.policy == DecisionPolicy::kGlobal;
  const auto better = [&](const Candidate& a, const Candidate& b) {
    return global ? a.path_cost < b.path_cost : a.utility > b.utility;
  };
  const auto same = [&](const Candidate& a, const Candidate& b) {
    return global ? a.path_cost == b.path_cost : a.utility == b.utility;
  };
  // an alternative with E*a = 0 is never started; staying starts nothing
  const auto viable = [&](int i) { return i == stay || record.candidates[i].utility > 0.0; };
  int best = -1;
  // staying is compared first, then net order: the first of equals wins
  std::vector<int> order;
  if (stay >= 0) order.push_back(stay);
  for (int i = 0; i < static_cast<int>(record.candidates.size()); ++i) {
    if (i != stay) order.push_back(i);
  }
  for (int i : order) {
    if (viable(i) && (best < 0 || better(record.candidates[i], record.candidates[best]))) best = i;
  }
  record.reason = global ? "cheapest path to the goal" : "highest utility E*a";
  if (best < 0) {
    record.chosen = -1;
    record.waiting = true;
    record.reason = "waiting: every alternative has E*a = 0";
    return -1;
  }
  for (int i : order) {
    if (i != best && viable(i) && same(record.candidates[i], record.candidates[best])) {
      record.tie = true;
      record.reason += i == stay || best == stay ? " (a tie: staying)" : " (a tie: net order)";
      break;
    }
  }
  if (stay >= 0 && best != stay) {
    const Candidate& s = record.candidates[stay];
    const Candidate& b = record.candidates[best];
    const double margin = global ? s.path_cost - b.path_cost : b.utility - s.utility;
    if (margin <= options_.hysteresis && options_.hysteresis > 0.0) {
      best = stay;
      record.reason = "gain within the hysteresis";
    }
  }
  record.chosen = best;
  return best;
}

void DecisionUnit::OnFired(const std::vector<int>& transitions, double time_s) {
  for (int t : transitions) {
    for (const petri::Arc& out : net_->transitions().at(t).outputs) entered_s_[out.place] = time_s;
  }
}

}  // namespace kitchensim::control::decision
