#include "control/petri/net.h"

#include <algorithm>
#include <deque>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "common/input_error.h"

namespace kitchensim::control::petri {
namespace {

bool IsPermit(const std::vector<Process>& processes, int place) {
  return std::any_of(processes.begin(), processes.end(),
                     [place](const Process& p) { return p.permit == place; });
}

}  // namespace

const char* ToString(GuardKind kind) {
  switch (kind) {
    case GuardKind::kAlways:
      return "always";
    case GuardKind::kLeave:
      return "leave";
    case GuardKind::kEvent:
      return "event";
    case GuardKind::kCondition:
      return "condition";
  }
  return "?";
}

std::string Describe(const Guard& guard) {
  std::string text = ToString(guard.kind);
  if (!guard.name.empty()) text += " " + guard.name;
  return text;
}

PetriNet::PetriNet(std::string name, std::string file, std::vector<Place> places,
                   std::vector<Transition> transitions, std::vector<Process> processes)
    : name_(std::move(name)),
      file_(std::move(file)),
      places_(std::move(places)),
      transitions_(std::move(transitions)),
      processes_(std::move(processes)) {
  successors_.resize(places_.size());
  for (std::size_t t = 0; t < transitions_.size(); ++t) {
    for (const Arc& in : transitions_[t].inputs) {
      if (in.place < 0 || in.place >= static_cast<int>(places_.size())) continue;
      if (IsPermit(processes_, in.place)) continue;
      for (const Arc& out : transitions_[t].outputs) {
        if (out.place < 0 || out.place >= static_cast<int>(places_.size())) continue;
        if (IsPermit(processes_, out.place)) continue;
        successors_[in.place].push_back(Edge{static_cast<int>(t), out.place});
      }
    }
  }
  Validate();
}

void PetriNet::Validate() const {
  const auto check_arcs = [&](const Transition& t, const std::vector<Arc>& arcs) {
    for (const Arc& arc : arcs) {
      if (arc.place < 0 || arc.place >= static_cast<int>(places_.size())) {
        throw InputError(file_, t.line, "transitions." + t.name, "arc to an unknown place");
      }
      if (arc.weight < 1) {
        throw InputError(file_, t.line, "transitions." + t.name, "arc weight must be at least 1");
      }
    }
  };
  for (std::size_t i = 0; i < places_.size(); ++i) {
    if (PlaceIndex(places_[i].name) != static_cast<int>(i)) {
      throw InputError(file_, places_[i].line, "places." + places_[i].name, "duplicate place name");
    }
    if (places_[i].initial_tokens < 0) {
      throw InputError(file_, places_[i].line, "places." + places_[i].name + ".tokens",
                       "a marking cannot be negative");
    }
  }
  for (std::size_t t = 0; t < transitions_.size(); ++t) {
    const Transition& tr = transitions_[t];
    if (TransitionIndex(tr.name) != static_cast<int>(t)) {
      throw InputError(file_, tr.line, "transitions." + tr.name, "duplicate transition name");
    }
    check_arcs(tr, tr.inputs);
    check_arcs(tr, tr.outputs);
    check_arcs(tr, tr.inhibitors);
    const bool has_task_input = std::any_of(tr.inputs.begin(), tr.inputs.end(), [&](const Arc& a) {
      return !IsPermit(processes_, a.place);
    });
    if (!has_task_input) {
      throw InputError(file_, tr.line, "transitions." + tr.name + ".from",
                       "a transition needs at least one input place (a transition without "
                       "input could fire forever)");
    }
  }
  // a net whose task places hold no token can never fire: every goal is out of reach
  std::vector<bool> reachable(places_.size(), false);
  for (std::size_t i = 0; i < places_.size(); ++i) {
    if (places_[i].initial_tokens == 0 || IsPermit(processes_, static_cast<int>(i))) continue;
    const std::vector<bool> from_here = Reachable(static_cast<int>(i));
    for (std::size_t q = 0; q < places_.size(); ++q) reachable[q] = reachable[q] || from_here[q];
  }
  if (std::none_of(reachable.begin(), reachable.end(), [](bool r) { return r; })) {
    throw InputError(file_, places_.empty() ? 0 : places_.front().line, "places",
                     "no place holds a token: without an initial marking nothing can fire and no "
                     "goal can be reached (mark the starting place with tokens: 1)");
  }
  for (std::size_t p = 0; p < processes_.size(); ++p) {
    const Process& process = processes_[p];
    if (process.goal < 0 || process.goal >= static_cast<int>(places_.size())) {
      throw InputError(file_, process.line, "processes." + process.name + ".goal",
                       "unknown goal place");
    }
    if (!reachable[process.goal]) {
      throw InputError(file_, process.line, "processes." + process.name + ".goal",
                       "the goal '" + places_[process.goal].name +
                           "' cannot be reached from the initial marking: no marked place leads "
                           "to it");
    }
    for (std::size_t i = 0; i < places_.size(); ++i) {
      if (places_[i].process != static_cast<int>(p) || places_[i].initial_tokens == 0) continue;
      if (static_cast<int>(i) == process.permit) continue;
      if (!Reachable(static_cast<int>(i))[process.goal]) {
        throw InputError(file_, places_[i].line, "processes." + process.name + ".goal",
                         "the goal '" + places_[process.goal].name +
                             "' cannot be reached from the initially marked place '" +
                             places_[i].name + "'");
      }
    }
  }
}

int PetriNet::PlaceIndex(const std::string& name) const {
  for (std::size_t i = 0; i < places_.size(); ++i) {
    if (places_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int PetriNet::TransitionIndex(const std::string& name) const {
  for (std::size_t i = 0; i < transitions_.size(); ++i) {
    if (transitions_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Marking PetriNet::InitialMarking() const {
  Marking m(places_.size());
  for (std::size_t i = 0; i < places_.size(); ++i) m[i] = places_[i].initial_tokens;
  return m;
}

bool PetriNet::IsEnabled(const Marking& marking, int transition, const NetSignals& signals) const {
  const Transition& t = transitions_.at(transition);
  if (!IsTokenEnabled(marking, transition)) return false;
  return t.guard.kind == GuardKind::kAlways || signals.holds(transition);
}

bool PetriNet::IsTokenEnabled(const Marking& marking, int transition) const {
  const Transition& t = transitions_.at(transition);
  for (const Arc& in : t.inputs) {
    if (marking.at(in.place) < in.weight) return false;
  }
  for (const Arc& inhibitor : t.inhibitors) {
    if (marking.at(inhibitor.place) >= inhibitor.weight) return false;
  }
  return true;
}

NetSignals SignalsFromNames(const PetriNet& net, const std::set<std::string>& events,
                            const std::set<std::string>& conditions,
                            const std::set<std::string>& left_skills) {
  NetSignals signals;
  for (const Transition& t : net.transitions()) {
    bool holds = false;
    switch (t.guard.kind) {
      case GuardKind::kAlways:
        holds = true;
        break;
      case GuardKind::kEvent:
        holds = events.count(t.guard.name) > 0;
        break;
      case GuardKind::kCondition:
        holds = conditions.count(t.guard.name) > 0;
        break;
      case GuardKind::kLeave:
        holds = std::any_of(t.inputs.begin(), t.inputs.end(), [&](const Arc& in) {
          const std::string& skill = net.places()[in.place].skill;
          return !skill.empty() && left_skills.count(skill) > 0;
        });
        break;
    }
    signals.guard_holds.push_back(holds ? 1 : 0);
  }
  return signals;
}

std::vector<int> PetriNet::Enabled(const Marking& marking, const NetSignals& signals) const {
  std::vector<int> out;
  for (std::size_t t = 0; t < transitions_.size(); ++t) {
    if (IsEnabled(marking, static_cast<int>(t), signals)) out.push_back(static_cast<int>(t));
  }
  return out;
}

void PetriNet::Fire(Marking& marking, int transition) const {
  const Transition& t = transitions_.at(transition);
  for (const Arc& in : t.inputs) {
    if (marking.at(in.place) < in.weight) {
      throw std::logic_error("PetriNet::Fire: transition '" + t.name + "' is not enabled");
    }
  }
  for (const Arc& in : t.inputs) marking[in.place] -= in.weight;
  for (const Arc& out : t.outputs) marking.at(out.place) += out.weight;
}

std::vector<std::vector<int>> PetriNet::Conflicts(const Marking& marking,
                                                  const std::vector<int>& enabled) const {
  // union-find over enabled transitions competing for the tokens of one place
  std::vector<int> parent(enabled.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  // one pass over the input arcs (linear in the size of the enabled set, so that the decision
  // cost grows linearly with the number of alternatives): the tokens each place must supply.
  // An arc whose tokens the transition puts straight back (a permit read by every transition
  // of its process) takes nothing away from the others and is left out.
  const auto reads_only = [&](int t, const Arc& in) {
    for (const Arc& out : transitions_[t].outputs) {
      if (out.place == in.place && out.weight >= in.weight) return true;
    }
    return false;
  };
  std::vector<int> demand(places_.size(), 0);
  for (int t : enabled) {
    for (const Arc& in : transitions_[t].inputs) {
      if (!reads_only(t, in)) demand[in.place] += in.weight;
    }
  }
  // a place whose tokens do not cover every consumer makes its consumers compete
  std::vector<int> first_user(places_.size(), -1);
  for (std::size_t i = 0; i < enabled.size(); ++i) {
    for (const Arc& in : transitions_[enabled[i]].inputs) {
      if (demand[in.place] <= marking[in.place] || reads_only(enabled[i], in)) continue;
      if (first_user[in.place] < 0) {
        first_user[in.place] = static_cast<int>(i);
      } else {
        parent[find(static_cast<int>(i))] = find(first_user[in.place]);
      }
    }
  }
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(enabled.size(), -1);
  for (std::size_t i = 0; i < enabled.size(); ++i) {
    const int root = find(static_cast<int>(i));
    if (group_of[root] < 0) {
      group_of[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of[root]].push_back(enabled[i]);
  }
  groups.erase(std::remove_if(groups.begin(), groups.end(),
                              [](const std::vector<int>& g) { return g.size() < 2; }),
               groups.end());
  return groups;
}

bool PetriNet::IsSuspended(const Marking& marking, int process) const {
  const int permit = processes_.at(process).permit;
  return permit >= 0 && marking.at(permit) == 0;
}

std::vector<int> PetriNet::ActiveSkillPlaces(const Marking& marking) const {
  std::vector<int> order(processes_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return processes_[a].priority > processes_[b].priority; });
  std::vector<int> out;
  for (int process : order) {
    if (IsSuspended(marking, process)) continue;
    for (std::size_t i = 0; i < places_.size(); ++i) {
      if (places_[i].process == process && marking[i] > 0 && !places_[i].skill.empty()) {
        out.push_back(static_cast<int>(i));
      }
    }
  }
  return out;
}

std::vector<int> PetriNet::StructuralConflicts() const {
  std::vector<int> out;
  for (std::size_t p = 0; p < places_.size(); ++p) {
    if (IsPermit(processes_, static_cast<int>(p))) continue;
    int count = 0;
    for (const Transition& t : transitions_) {
      for (const Arc& in : t.inputs) count += in.place == static_cast<int>(p);
    }
    if (count > 1) out.push_back(static_cast<int>(p));
  }
  return out;
}

std::vector<int> PetriNet::DeadEnds() const {
  std::vector<int> out;
  for (std::size_t p = 0; p < places_.size(); ++p) {
    if (IsPermit(processes_, static_cast<int>(p))) continue;
    const int goal = processes_[places_[p].process].goal;
    if (!Reachable(static_cast<int>(p))[goal]) out.push_back(static_cast<int>(p));
  }
  return out;
}

std::vector<bool> PetriNet::Reachable(int from) const {
  std::vector<bool> seen(places_.size(), false);
  std::deque<int> queue{from};
  seen.at(from) = true;
  while (!queue.empty()) {
    const int p = queue.front();
    queue.pop_front();
    for (const Edge& e : successors_[p]) {
      if (!seen[e.to]) {
        seen[e.to] = true;
        queue.push_back(e.to);
      }
    }
  }
  return seen;
}

}  // namespace kitchensim::control::petri
