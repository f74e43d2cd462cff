#include "control/petri/net_loader.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <vector>

#include "common/input_error.h"
#include "common/yaml_node.h"

namespace kitchensim::control::petri {
namespace {

std::string Name(const YamlNode& node) {
  const std::string s = node.AsString();
  const bool ok = !s.empty() && !std::isdigit(static_cast<unsigned char>(s[0])) &&
                  std::all_of(s.begin(), s.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                  });
  if (!ok) node.Fail("expected a name of letters, digits and '_', found '" + s + "'");
  return s;
}

int ProcessIndex(const std::vector<Process>& processes, const YamlNode& node) {
  const std::string name = Name(node);
  for (std::size_t i = 0; i < processes.size(); ++i) {
    if (processes[i].name == name) return static_cast<int>(i);
  }
  std::string names;
  for (const Process& p : processes) names += (names.empty() ? "" : ", ") + p.name;
  node.Fail("unknown process '" + name + "' (the processes are: " + names + ")");
}

// A condition guard may carry the condition's parameters beside its name; the task layer
// (control/task/task_definition.h) checks them against its vocabulary.
Guard ParseGuard(const YamlNode& node) {
  if (node.IsScalar()) {
    const std::string s = node.AsString();
    if (s == "always") return Guard{GuardKind::kAlways, "", node.line()};
    if (s == "leave") return Guard{GuardKind::kLeave, "", node.line()};
    node.Fail("expected 'always', 'leave', {event: NAME} or {condition: NAME, ...}, found '" + s +
              "'");
  }
  if (!node.IsMap()) node.Fail("expected 'always', 'leave', {event: NAME} or {condition: NAME}");
  const auto event = node.Find("event");
  const auto condition = node.Find("condition");
  if (event && condition) node.Fail("expected one of 'event' or 'condition', not both");
  if (event) {
    node.ExpectKeys({"event"});
    return Guard{GuardKind::kEvent, Name(*event), node.line()};
  }
  if (!condition) node.Fail("expected 'event' or 'condition' in the guard");
  return Guard{GuardKind::kCondition, Name(*condition), node.line()};
}

class NetReader {
 public:
  explicit NetReader(const YamlNode& root) : root_(root) {}

  PetriNet Read() {
    // the task layer's sections (control/task/task_definition.h) stand beside the net's
    root_.ExpectKeys({"net", "description", "goal", "processes", "places", "transitions", "skills",
                      "resources", "robot", "hearing", "association", "policies", "conditions"});
    const std::string name = Name(root_.Get("net"));
    ReadProcesses();
    for (const YamlNode& node : root_.Get("places").Elements()) ReadPlace(node);
    ResolveGoals();
    AddPermits();
    for (const YamlNode& node : root_.Get("transitions").Elements()) ReadTransition(node);
    return PetriNet(name, root_.file(), std::move(places_), std::move(transitions_),
                    std::move(processes_));
  }

 private:
  void ReadProcesses() {
    const auto goal = root_.Find("goal");
    const auto processes = root_.Find("processes");
    if (goal && processes) {
      goal->Fail("give the goal inside 'processes' when the net has processes");
    }
    if (!goal && !processes) root_.Fail("missing required key 'goal' (or 'processes')");
    if (goal) {
      processes_.push_back(Process{"main", 0, -1, -1, root_.line()});
      goals_.push_back(*goal);
      preemptible_.push_back(false);
      return;
    }
    for (const YamlNode& node : processes->Elements()) {
      node.ExpectKeys({"name", "goal", "priority", "preemptible"});
      Process process;
      process.name = Name(node.Get("name"));
      for (const Process& other : processes_) {
        if (other.name == process.name) node.Get("name").Fail("duplicate process name");
      }
      // in an int: a larger number would wrap (the transitions' priorities have the same range)
      if (auto p = node.Find("priority"))
        process.priority = static_cast<int>(p->AsIntIn(-1000, 1000));
      process.line = node.line();
      processes_.push_back(process);
      goals_.push_back(node.Get("goal"));
      preemptible_.push_back(node.GetBool("preemptible", false));
    }
    if (processes_.empty()) processes->Fail("expected at least one process");
  }

  void ReadPlace(const YamlNode& node) {
    Place place;
    place.line = node.line();
    if (node.IsScalar()) {
      place.name = Name(node);
    } else {
      node.ExpectKeys({"name", "skill", "tokens", "process"});
      place.name = Name(node.Get("name"));
      if (auto s = node.Find("skill")) place.skill = Name(*s);
      if (auto t = node.Find("tokens")) {
        const std::int64_t tokens = t->AsInt();
        if (tokens < 0) t->Fail("a marking cannot be negative");
        place.initial_tokens = static_cast<int>(tokens);
      }
      if (auto p = node.Find("process")) place.process = ProcessIndex(processes_, *p);
    }
    if (place_nodes_.count(place.name)) {
      node.Fail("duplicate place name '" + place.name + "'");
    }
    place_nodes_.emplace(place.name, node);
    places_.push_back(place);
  }

  int PlaceIndex(const YamlNode& node) const {
    const std::string name = Name(node);
    for (std::size_t i = 0; i < places_.size(); ++i) {
      if (places_[i].name == name) return static_cast<int>(i);
    }
    node.Fail("arc to an unknown place '" + name + "'");
  }

  void ResolveGoals() {
    for (std::size_t p = 0; p < processes_.size(); ++p) {
      processes_[p].goal = PlaceIndex(goals_[p]);
      if (places_[processes_[p].goal].process != static_cast<int>(p)) {
        goals_[p].Fail("the goal of process '" + processes_[p].name +
                       "' must be one of its own places");
      }
    }
  }

  void AddPermits() {
    for (std::size_t p = 0; p < processes_.size(); ++p) {
      if (!preemptible_[p]) continue;
      Place permit;
      permit.name = processes_[p].name + "_permit";
      if (place_nodes_.count(permit.name)) {
        place_nodes_.at(permit.name)
            .Fail("the name '" + permit.name + "' is reserved for the permit of process '" +
                  processes_[p].name + "'");
      }
      permit.process = static_cast<int>(p);
      permit.initial_tokens = 1;
      permit.line = processes_[p].line;
      processes_[p].permit = static_cast<int>(places_.size());
      places_.push_back(permit);
    }
  }

  std::vector<Arc> ReadArcs(const YamlNode& node) const {
    std::vector<Arc> arcs;
    for (const YamlNode& e : node.Elements()) {
      Arc arc;
      if (e.IsScalar()) {
        arc.place = PlaceIndex(e);
      } else {
        e.ExpectKeys({"place", "weight"});
        arc.place = PlaceIndex(e.Get("place"));
        if (auto w = e.Find("weight")) {
          const std::int64_t weight = w->AsInt();
          if (weight < 1) w->Fail("an arc weight must be at least 1");
          arc.weight = static_cast<int>(weight);
        }
      }
      arcs.push_back(arc);
    }
    return arcs;
  }

  void ReadTransition(const YamlNode& node) {
    node.ExpectKeys({"name", "from", "to", "guard", "switch", "preempts", "resumes", "inhibitors",
                     "priority", "min_dwell_s", "completes", "needs_utility", "effects"});
    Transition t;
    t.name = Name(node.Get("name"));
    t.line = node.line();
    for (const Transition& other : transitions_) {
      if (other.name == t.name) node.Get("name").Fail("duplicate transition name");
    }
    const auto from = node.Find("from");
    if (!from || from->size() == 0) {
      (from ? *from : node)
          .Fail(
              "a transition needs at least one input place in 'from' (a transition without "
              "input could fire forever)");
    }
    t.inputs = ReadArcs(*from);
    if (auto to = node.Find("to")) t.outputs = ReadArcs(*to);
    if (auto g = node.Find("guard")) t.guard = ParseGuard(*g);
    t.optional_switch = node.GetBool("switch", false);
    t.completes = node.GetBool("completes", t.guard.kind == GuardKind::kLeave);
    t.needs_utility = node.GetBool("needs_utility", false);
    if (auto i = node.Find("inhibitors")) t.inhibitors = ReadArcs(*i);
    if (auto p = node.Find("priority")) {
      const std::int64_t priority = p->AsInt();
      if (priority < -1000 || priority > 1000) p->Fail("expected a priority from -1000 to 1000");
      t.priority = static_cast<int>(priority);
    }
    if (auto d = node.Find("min_dwell_s")) {
      if (!t.optional_switch) d->Fail("only an optional switch ('switch: true') has a dwell time");
      t.min_dwell_s = d->AsDoubleIn(0.0, 3600.0);
    }

    // a transition of a preemptible process reads that process's permit
    const int process = places_[t.inputs.front().place].process;
    const int own_permit = processes_[process].permit;
    if (own_permit >= 0) {
      t.inputs.push_back(Arc{own_permit, 1});
      t.outputs.push_back(Arc{own_permit, 1});
    }
    if (auto p = node.Find("preempts")) {
      const int target = ProcessIndex(processes_, *p);
      if (processes_[target].permit < 0 || target == process) {
        p->Fail("can only preempt another process that is marked 'preemptible: true'");
      }
      t.inputs.push_back(Arc{processes_[target].permit, 1});
    }
    if (auto r = node.Find("resumes")) {
      const int target = ProcessIndex(processes_, *r);
      if (processes_[target].permit < 0 || target == process) {
        r->Fail("can only resume another process that is marked 'preemptible: true'");
      }
      t.outputs.push_back(Arc{processes_[target].permit, 1});
    }
    transitions_.push_back(std::move(t));
  }

  YamlNode root_;
  std::vector<Process> processes_;
  std::vector<YamlNode> goals_;
  std::vector<bool> preemptible_;
  std::vector<Place> places_;
  std::map<std::string, YamlNode> place_nodes_;
  std::vector<Transition> transitions_;
};

}  // namespace

PetriNet LoadNetFile(const std::filesystem::path& path) {
  return NetReader(YamlNode::LoadFile(path)).Read();
}

PetriNet LoadNetString(const std::string& text, const std::string& name) {
  return NetReader(YamlNode::LoadString(text, name)).Read();
}

PetriNet LoadNet(const YamlNode& root) { return NetReader(root).Read(); }

}  // namespace kitchensim::control::petri
