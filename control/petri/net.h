#pragma once

#include <set>
#include <string>
#include <vector>

namespace kitchensim::control::petri {

/// When a transition may fire, besides its input places holding enough tokens.
enum class GuardKind {
  kAlways,     ///< as soon as it is token-enabled
  kLeave,      ///< the leave condition (lambda) of the skill of one of its input places holds
  kEvent,      ///< a named discrete event occurred this tick (a sound, a fall, a fault)
  kCondition,  ///< a named condition holds this tick (e.g. audio and vision agree)
};

struct Guard {
  GuardKind kind = GuardKind::kAlways;
  std::string name;  ///< the event or condition name; empty otherwise
  int line = 0;      ///< where it is written
};

/// A weighted arc between a place and a transition.
struct Arc {
  int place = 0;   ///< index into PetriNet::places()
  int weight = 1;  ///< tokens moved, >= 1
};

/// A place: a Primitive Skill when `skill` is set (sec. 3.3: "associating every PS to a place"),
/// otherwise a plain state (a junction, the goal, a permit).
struct Place {
  std::string name;
  std::string skill;
  int process = 0;  ///< index into PetriNet::processes()
  int initial_tokens = 0;
  int line = 0;  ///< where it is defined in its file
};

struct Transition {
  std::string name;
  std::vector<Arc> inputs;
  std::vector<Arc> outputs;
  Guard guard;
  /// An optional switch between alternatives: it may fire but need not, so the decision unit
  /// compares it with staying in the current place (the head/hand camera switch of sec. 5.2).
  bool optional_switch = false;
  /// Inhibitor arcs: the transition is enabled only while each of these places holds fewer
  /// tokens than the arc's weight.
  std::vector<Arc> inhibitors;
  /// Among enabled transitions competing for tokens, only those of the highest priority are
  /// alternatives (a fixed priority the net states; 0 by default).
  int priority = 0;
  /// An optional switch is not an alternative before its input place has been held this long:
  /// the skill's sensors get time for their first measurements [s].
  double min_dwell_s = 0.0;
  /// Firing it completes the skills of its input places (their memory factors rise); otherwise
  /// it aborts them, left before their goal (their memory factors fall). By default a leave
  /// guard completes and every other guard aborts; the net may say otherwise (`completes:`).
  bool completes = false;
  /// Taken only while the skill it leads to has E*a > 0, conflict or not: a lone way on into a
  /// skill whose resources see nothing it can work with (the assembly's insert with the cell's
  /// cameras dark) waits, as a conflict whose every alternative is at 0 does. Off by default:
  /// a search or a listener starts with nothing seen yet, and must.
  bool needs_utility = false;
  int line = 0;
};

/// A process of the net: the main task or one that runs beside it, such as the listening
/// process that can preempt the main task (sec. 3.3). Preemption is expressed in plain P/T
/// terms so that PNML tools see the same net: a preemptible process gets a permit place holding
/// one token, every transition of the process reads it (an input and an output arc), a
/// preempting transition consumes it and a resuming one gives it back.
struct Process {
  std::string name;
  int priority = 0;  ///< higher runs first when the runner picks a motion
  int goal = -1;     ///< index of the process's goal place
  int permit = -1;   ///< the permit place of a preemptible process, -1 otherwise
  int line = 0;
};

/// Which guards hold this tick: one entry per transition (indexed like PetriNet::transitions()),
/// as the task layer evaluates its conditions, events and leave conditions. A missing entry is
/// false; kAlways guards hold whatever it says.
struct NetSignals {
  std::vector<char> guard_holds;
  bool holds(int transition) const {
    return transition < static_cast<int>(guard_holds.size()) && guard_holds[transition] != 0;
  }
};

using Marking = std::vector<int>;  ///< tokens per place, indexed like PetriNet::places()

/// A place/transition net modelling a task (sec. 3.3): the model, immutable after loading.
/// Markings and signals are per-episode state passed in.
class PetriNet {
 public:
  /// Builds and validates a net. @throws InputError (with `file` and the element's line) when an
  /// arc names an unknown place, a transition has no input, a weight is below 1, a name is
  /// duplicated, or a process's goal is unreachable from the places its initial marking holds.
  PetriNet(std::string name, std::string file, std::vector<Place> places,
           std::vector<Transition> transitions, std::vector<Process> processes);

  const std::string& name() const { return name_; }
  const std::string& file() const { return file_; }
  const std::vector<Place>& places() const { return places_; }
  const std::vector<Transition>& transitions() const { return transitions_; }
  const std::vector<Process>& processes() const { return processes_; }
  int PlaceIndex(const std::string& name) const;       ///< -1 when absent
  int TransitionIndex(const std::string& name) const;  ///< -1 when absent

  Marking InitialMarking() const;
  /// Token-enabled and guard satisfied.
  bool IsEnabled(const Marking& marking, int transition, const NetSignals& signals) const;
  /// Its input places hold enough tokens and its inhibitor places few enough (guard aside).
  bool IsTokenEnabled(const Marking& marking, int transition) const;
  /// Every enabled transition, in net order.
  std::vector<int> Enabled(const Marking& marking, const NetSignals& signals) const;
  /// Fires `transition`. @throws std::logic_error when it is not token-enabled.
  void Fire(Marking& marking, int transition) const;
  /// Enabled transitions grouped into conflicts: transitions that take tokens from one place
  /// whose tokens do not suffice for all of them. Tokens a transition puts straight back (its
  /// process's permit) are not taken. Groups of one are not conflicts and are left out.
  /// Firing every transition of a conflict-free set one after the other is always possible when
  /// the ones that take a permit for good (preemptions) fire last; DecisionStep orders them so.
  std::vector<std::vector<int>> Conflicts(const Marking& marking,
                                          const std::vector<int>& enabled) const;

  /// The process is preemptible and its permit is taken.
  bool IsSuspended(const Marking& marking, int process) const;
  /// Marked skill places of processes that are not suspended, highest priority first.
  std::vector<int> ActiveSkillPlaces(const Marking& marking) const;

  /// Places with more than one output transition: where a decision is needed.
  std::vector<int> StructuralConflicts() const;
  /// Places from which the goal of their process cannot be reached.
  std::vector<int> DeadEnds() const;
  /// Places reachable from `from` through the place graph (p -> q when a transition takes a
  /// token from p and puts one on q), `from` included. Indexed by place.
  std::vector<bool> Reachable(int from) const;

  /// The place graph as adjacency: for each place, (transition, output place) pairs. Permit
  /// places are left out because they carry no task state.
  struct Edge {
    int transition;
    int to;
  };
  const std::vector<std::vector<Edge>>& successors() const { return successors_; }

 private:
  void Validate() const;

  std::string name_;
  std::string file_;
  std::vector<Place> places_;
  std::vector<Transition> transitions_;
  std::vector<Process> processes_;
  std::vector<std::vector<Edge>> successors_;
};

/// Signals from names, for tests and hand-driven nets: a leave guard holds when the skill of one
/// of its inputs is in `left_skills`, an event guard when its name is in `events`, a condition
/// guard when its name is in `conditions`.
NetSignals SignalsFromNames(const PetriNet& net, const std::set<std::string>& events,
                            const std::set<std::string>& conditions,
                            const std::set<std::string>& left_skills);

const char* ToString(GuardKind kind);
/// "leave", "event sound_fell", "condition T1", "always".
std::string Describe(const Guard& guard);

}  // namespace kitchensim::control::petri
