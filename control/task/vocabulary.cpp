#include "control/task/vocabulary.h"

#include "control/task/vocabulary/standard_vocabulary.h"

namespace kitchensim::control {
namespace {

const std::vector<std::pair<std::string, std::string>>& EventTable() {
  static const std::vector<std::pair<std::string, std::string>> kEvents = {
      {"sound", "a sound that is not the robot's own contact, at its onset"},
      {"sound_refined",
       "the current sound's final report (the whole event heard) changed its class"},
  };
  return kEvents;
}

template <class T>
std::unique_ptr<const T> Build(const std::vector<VocabularyEntry<T>>& entries, const char* kind,
                               const YamlNode& name, const ParameterSource& source,
                               const ParameterNames& names) {
  const std::string wanted = name.AsString();
  for (const VocabularyEntry<T>& e : entries) {
    if (e.name != wanted) continue;
    ParameterSource named = source;
    named.entry = std::string(kind) + " '" + wanted + "'";
    return e.build(named, names);
  }
  std::string known;
  for (const VocabularyEntry<T>& e : entries) known += (known.empty() ? "" : ", ") + e.name;
  name.Fail(std::string("unknown ") + kind + " '" + wanted + "' (the known " + kind +
            "s are: " + known + "; `kitchensim vocabulary` lists them with their parameters)");
}

template <class T>
void Describe(std::string& out, const char* title, const std::vector<VocabularyEntry<T>>& entries) {
  out += std::string(title) + "\n";
  for (const VocabularyEntry<T>& e : entries) {
    out += "  " + e.name + (e.frame.empty() ? "" : " (frame " + e.frame + ")") + ": " +
           e.description + "\n";
    for (const ParameterSpec& p : e.parameters) out += "      " + DescribeParameter(p) + "\n";
  }
  out += "\n";
}

}  // namespace

std::unique_ptr<const MotionController> Vocabulary::BuildController(
    const YamlNode& name, const ParameterSource& source, const ParameterNames& names) const {
  return Build(controllers_, "controller", name, source, names);
}

std::unique_ptr<const TaskCondition> Vocabulary::BuildCondition(const YamlNode& name,
                                                                const ParameterSource& source,
                                                                const ParameterNames& names) const {
  return Build(conditions_, "condition", name, source, names);
}

std::unique_ptr<const TaskEffect> Vocabulary::BuildEffect(const YamlNode& name,
                                                          const ParameterSource& source,
                                                          const ParameterNames& names) const {
  return Build(effects_, "effect", name, source, names);
}

const VocabularyEntry<MotionController>* Vocabulary::FindController(const std::string& name) const {
  for (const auto& e : controllers_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

TaskEvent Vocabulary::Event(const YamlNode& name) const {
  const std::string wanted = name.AsString();
  const auto& table = EventTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].first == wanted) return static_cast<TaskEvent>(i);
  }
  std::string known;
  for (const auto& [n, d] : table) known += (known.empty() ? "" : ", ") + n;
  name.Fail("unknown event '" + wanted + "' (the known events are: " + known + ")");
}

std::vector<std::pair<std::string, std::string>> Vocabulary::events() const { return EventTable(); }

Vocabulary StandardVocabulary() {
  Vocabulary v;
  vocabulary::RegisterLookControllers(v);
  vocabulary::RegisterArmControllers(v);
  vocabulary::RegisterHandControllers(v);
  vocabulary::RegisterConditions(v);
  vocabulary::RegisterEffects(v);
  return v;
}

std::string DescribeVocabulary(const Vocabulary& v) {
  std::string out;
  Describe(out, "controllers (a skill's hybrid_motion.controller; parameters in set_points/gains):",
           v.controllers());
  Describe(out,
           "conditions (a skill's leave_condition, or a transition's guard: {condition: ...}):",
           v.conditions());
  Describe(out, "effects (a transition's effects: [...]):", v.effects());
  out += "events (a transition's guard: {event: ...}):\n";
  for (const auto& [name, description] : v.events()) out += "  " + name + ": " + description + "\n";
  return out;
}

}  // namespace kitchensim::control
