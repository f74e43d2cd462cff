#include "control/skills/skill_library.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "common/input_error.h"
#include "common/yaml_node.h"
#include "control/skills/affinity.h"
#include "control/skills/memory_factor.h"

namespace kitchensim::control {
namespace {

const std::set<std::string> kFrames = {"W", "B", "E", "H", "C", "P", "M", "O"};
const std::set<std::string> kVerbs = {"activate", "open", "close"};

bool IsIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string Identifier(const YamlNode& node) {
  const std::string s = node.AsString();
  if (!IsIdentifier(s)) {
    node.Fail("expected a name of letters, digits and '_' (not starting with a digit), found '" +
              s + "'");
  }
  return s;
}

std::string JoinSet(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

// Builds a library skill by skill; rule bases are cached by resolved path.
class SkillLibraryBuilder {
 public:
  void AddFile(const YamlNode& root) {
    if (root.IsMap() && root.Has("skills")) {
      root.ExpectKeys({"skills"});
      for (const YamlNode& node : root.Get("skills").Elements()) AddSkill(node);
    } else {
      AddSkill(root);
    }
  }

  SkillLibrary Finish() {
    ComputeAffinities();
    return std::move(library_);
  }

 private:
  void AddSkill(const YamlNode& node) {
    node.ExpectKeys({"skill", "description", "goals", "comparison", "affinity", "resources",
                     "hybrid_motion", "leave_condition", "commands", "memory", "timeout_s"});
    Skill skill;
    skill.file = node.file();
    skill.line = node.line();
    const YamlNode name_node = node.Get("skill");
    skill.name = Identifier(name_node);
    if (library_.IndexOf(skill.name) >= 0) {
      const Skill& first = library_.skills_[library_.IndexOf(skill.name)];
      name_node.Fail("duplicate skill name (first defined at " + first.file + ":" +
                     std::to_string(first.line) + ")");
    }
    ParseGoals(node.Get("goals"), skill);
    if (auto a = node.Find("affinity")) skill.affinity_override = a->AsDoubleIn(0.0, 1.0);
    if (auto c = node.Find("comparison")) {
      ParseComparison(*c, skill);
    } else if (!skill.affinity_override) {
      node.Fail("missing required key 'comparison' (or an 'affinity' override)");
    }
    ParseResources(node.Get("resources"), skill);
    ParseHybridMotion(node.Get("hybrid_motion"), skill.hybrid_motion);
    ParseLeaveCondition(node.Get("leave_condition"), skill.leave_condition);
    if (auto c = node.Find("commands")) ParseCommands(*c, skill.commands);
    if (auto m = node.Find("memory")) ParseMemory(*m, skill.memory);
    if (auto t = node.Find("timeout_s")) skill.timeout_s = t->AsDoubleIn(0.01, 1e6);
    library_.skills_.push_back(std::move(skill));
    comparison_lines_.push_back(node.Has("comparison") ? node.Get("comparison").line()
                                                       : node.line());
  }

  static void ParseGoals(const YamlNode& node, Skill& skill) {
    if (node.IsScalar()) {
      skill.goals.push_back(Identifier(node));
      return;
    }
    for (const YamlNode& g : node.Elements()) {
      const std::string goal = Identifier(g);
      if (std::find(skill.goals.begin(), skill.goals.end(), goal) != skill.goals.end()) {
        g.Fail("goal listed twice");
      }
      skill.goals.push_back(goal);
    }
    if (skill.goals.empty()) node.Fail("expected at least one goal");
  }

  static void ParseComparison(const YamlNode& node, Skill& skill) {
    node.ExpectKeys({"parameter", "value", "gain"});
    const YamlNode parameter = node.Get("parameter");
    const std::string kind = parameter.AsString();
    if (kind == "time") {
      skill.comparison.kind = ComparisonKind::kTime;
    } else if (kind == "accuracy") {
      skill.comparison.kind = ComparisonKind::kAccuracy;
    } else {
      parameter.Fail(
          "expected 'time' (seconds) or 'accuracy' (positional error in metres), found '" + kind +
          "'");
    }
    const YamlNode value = node.Get("value");
    skill.comparison.value = value.AsDouble();
    if (!(skill.comparison.value > 0.0)) value.Fail("expected a positive number");
    if (auto gain = node.Find("gain")) skill.comparison.gain = gain->AsDoubleIn(0.0, 1.0);
  }

  void ParseResources(const YamlNode& node, Skill& skill) {
    std::set<std::string> seen;
    for (const YamlNode& column_node : node.Elements()) {
      column_node.ExpectKeys({"column", "cooperative"});
      ResourceColumn column;
      column.name = Identifier(column_node.Get("column"));
      const YamlNode rows = column_node.Get("cooperative");
      for (const YamlNode& r : rows.Elements()) {
        r.ExpectKeys({"resource", "rule_base", "quality"});
        SkillResource resource;
        const YamlNode id = r.Get("resource");
        resource.id = Identifier(id);
        resource.line = id.line();
        if (!seen.insert(resource.id).second) id.Fail("resource listed twice in this skill");
        const auto rule_base = r.Find("rule_base");
        const auto quality = r.Find("quality");
        if (rule_base && quality) r.Fail("give either 'rule_base' or 'quality', not both");
        if (rule_base) {
          resource.rule_base_path = rule_base->ResolvePath(rule_base->AsString()).string();
          std::error_code ec;  // named here, where the skill file's line is known (issue 18)
          if (!std::filesystem::is_regular_file(resource.rule_base_path, ec)) {
            rule_base->Fail("rule base file '" + resource.rule_base_path + "' not found");
          }
          resource.rule_base = RuleBaseAt(resource.rule_base_path);
        }
        if (quality) resource.quality = quality->AsDoubleIn(0.0, 1.0);
        column.cooperative.push_back(std::move(resource));
      }
      if (column.cooperative.empty()) rows.Fail("expected at least one resource in the column");
      skill.resources.push_back(std::move(column));
    }
  }

  std::shared_ptr<const fuzzy::RuleBase> RuleBaseAt(const std::string& path) {
    std::error_code ec;
    const std::string key = std::filesystem::weakly_canonical(path, ec).string();
    const std::string& cache_key = ec ? path : key;
    auto it = rule_base_cache_.find(cache_key);
    if (it != rule_base_cache_.end()) return it->second;
    auto loaded = std::make_shared<const fuzzy::RuleBase>(fuzzy::RuleBase::LoadFile(path));
    rule_base_cache_[cache_key] = loaded;
    library_.rule_bases_.push_back(loaded);
    return loaded;
  }

  static void ParseHybridMotion(const YamlNode& node, HybridMotion& hm) {
    node.ExpectKeys({"controller", "control_frame", "set_points", "gains"});
    hm.controller = Identifier(node.Get("controller"));
    hm.line = node.Get("controller").line();
    if (const auto frame = node.Find("control_frame")) {
      hm.control_frame = frame->AsString();
      hm.control_frame_line = frame->line();
      if (!kFrames.count(hm.control_frame)) {
        frame->Fail("expected one of the frames " + JoinSet(kFrames) + ", found '" +
                    hm.control_frame + "'");
      }
    }
    // the controller's typed parameters are checked by the task vocabulary
    hm.set_points = node.Find("set_points");
    hm.gains = node.Find("gains");
  }

  static void ParseLeaveCondition(const YamlNode& node, LeaveCondition& lambda) {
    node.ExpectKeys({"condition", "parameters"});
    lambda.condition = Identifier(node.Get("condition"));
    lambda.parameters = node.Find("parameters");
    lambda.node = node;
    lambda.line = node.line();
  }

  static void ParseCommands(const YamlNode& node, std::vector<SkillCommand>& commands) {
    for (const YamlNode& c : node.Elements()) {
      c.ExpectKeys({"command", "resource"});
      const YamlNode verb = c.Get("command");
      SkillCommand command{verb.AsString(), Identifier(c.Get("resource")), c.line()};
      if (!kVerbs.count(command.verb)) {
        verb.Fail("expected one of " + JoinSet(kVerbs) + ", found '" + command.verb + "'");
      }
      commands.push_back(std::move(command));
    }
  }

  static void ParseMemory(const YamlNode& node, MemoryFactorConfig& m) {
    node.ExpectKeys({"initial", "minimum", "maximum", "abort_step", "success_step"});
    m.initial = node.GetDouble("initial", m.initial);
    m.minimum = node.GetDouble("minimum", m.minimum);
    m.maximum = node.GetDouble("maximum", m.maximum);
    m.abort_step = node.GetDouble("abort_step", m.abort_step);
    m.success_step = node.GetDouble("success_step", m.success_step);
    try {
      ValidateMemoryFactorConfig(m);
    } catch (const std::invalid_argument& e) {
      node.Fail(std::string(e.what()).substr(std::string("memory factor: ").size()));
    }
  }

  // Eq. (4) compares skills reaching the same goal; comparing a time with an accuracy would be
  // meaningless, so such a library is rejected.
  void ComputeAffinities() {
    std::map<std::string, std::size_t> first_with_goal;
    for (std::size_t i = 0; i < library_.skills_.size(); ++i) {
      const Skill& skill = library_.skills_[i];
      if (skill.comparison.value <= 0.0) continue;  // an override without comparison
      for (const std::string& goal : skill.goals) {
        auto [it, inserted] = first_with_goal.emplace(goal, i);
        const Skill& other = library_.skills_[it->second];
        if (!inserted && other.comparison.kind != skill.comparison.kind) {
          throw InputError(skill.file, comparison_lines_[i], skill.name + ".comparison.parameter",
                           std::string("skills reaching goal '") + goal +
                               "' must share one comparison parameter: this skill compares " +
                               ToString(skill.comparison.kind) + ", '" + other.name +
                               "' compares " + ToString(other.comparison.kind));
        }
      }
    }
    for (std::size_t i = 0; i < library_.skills_.size(); ++i) {
      library_.affinities_.push_back(library_.AffinityFor(i, library_.skills_[i].goals.front()));
    }
  }

  SkillLibrary library_;
  std::vector<int> comparison_lines_;
  std::map<std::string, std::shared_ptr<const fuzzy::RuleBase>> rule_base_cache_;
};

const char* ToString(ComparisonKind kind) {
  return kind == ComparisonKind::kTime ? "time" : "accuracy";
}

SkillLibrary SkillLibrary::LoadFiles(const std::vector<std::filesystem::path>& files) {
  SkillLibraryBuilder builder;
  for (const auto& file : files) builder.AddFile(YamlNode::LoadFile(file));
  return builder.Finish();
}

SkillLibrary SkillLibrary::LoadDirectory(const std::filesystem::path& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    throw InputError(directory.string(), 0, "", "expected a folder of skill files");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return LoadFiles(files);
}

SkillLibrary SkillLibrary::LoadStrings(
    const std::vector<std::pair<std::string, std::string>>& texts) {
  SkillLibraryBuilder builder;
  for (const auto& [text, name] : texts) builder.AddFile(YamlNode::LoadString(text, name));
  return builder.Finish();
}

int SkillLibrary::IndexOf(const std::string& name) const {
  for (std::size_t i = 0; i < skills_.size(); ++i) {
    if (skills_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

const Skill& SkillLibrary::Get(const std::string& name) const {
  const int index = IndexOf(name);
  if (index < 0) throw std::out_of_range("no skill named '" + name + "'");
  return skills_[index];
}

double SkillLibrary::AffinityFor(std::size_t index, const std::string& goal) const {
  const Skill& skill = skills_.at(index);
  if (std::find(skill.goals.begin(), skill.goals.end(), goal) == skill.goals.end()) return 0.0;
  if (skill.affinity_override) return *skill.affinity_override;
  // p_opt: the a-priori optimal (smallest) comparison value among the skills reaching the goal
  double p_opt = std::numeric_limits<double>::infinity();
  for (const Skill& other : skills_) {
    const bool reaches =
        std::find(other.goals.begin(), other.goals.end(), goal) != other.goals.end();
    if (reaches && other.comparison.value > 0.0) p_opt = std::min(p_opt, other.comparison.value);
  }
  return Affinity(skill.goals, goal, skill.comparison.value, p_opt, skill.comparison.gain);
}

}  // namespace kitchensim::control
