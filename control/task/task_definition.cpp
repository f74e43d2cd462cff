#include "control/task/task_definition.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "common/input_error.h"
#include "common/message_text.h"
#include "control/decision/decision_unit.h"
#include "control/petri/net_loader.h"

namespace kitchensim::control {
namespace {

namespace fs = std::filesystem;

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

Schema<TaskRobotNames> RobotSchema() {
  Schema<TaskRobotNames> s;
  s.Text("tcp", "", "the tool centre point link the arm controls", &TaskRobotNames::tcp)
      .Required()
      .Text("head_camera", "", "the camera frame the head points at its targets",
            &TaskRobotNames::head_camera)
      .Required()
      .Text("posture_link", "",
            "of the start postures inverse kinematics finds, the one with this link lowest "
            "(an elbow out of the head's view)",
            &TaskRobotNames::posture_link)
      .Required()
      .Number("reach_m", "", "m", 0.05, 10.0,
              "farthest object distance from the arm's shoulder (T4 beyond it)",
              &TaskRobotNames::reach_m)
      .Number("max_tcp_speed_mps", "", "m/s", 0.01, 5.0,
              "the tcp speed of a motion at full speed (speed fractions scale it)",
              &TaskRobotNames::max_tcp_speed_mps)
      .Number("head_gain", "", "1/s", 0.01, 100.0,
              "the head's look-at rate gain (a skill's controller may set its own)",
              &TaskRobotNames::head_gain)
      .Number("gripper_open_width_m", "", "m", 0.005, 0.5, "the gripper fully open",
              &TaskRobotNames::gripper_open_width_m)
      .Integer("start_ik_seeds", "", 1, 1000, "inverse-kinematics seeds for the start posture",
               &TaskRobotNames::start_ik_seeds);
  return s;
}

Schema<HearingOptions> HearingSchema() {
  Schema<HearingOptions> s;
  s.Number("match_deg", "", "deg", 0.1, 180.0,
           "a direction within this angle of a sound's explains it (doubled for a blunt peak)",
           &HearingOptions::match_deg)
      .Number("blunt_sharpness", "", "", 0.0, 1.0,
              "a direction peak blunter than this is taken for the contact it coincides with",
              &HearingOptions::blunt_sharpness)
      .Number("sharp_peak", "", "", 0.01, 1.0,
              "a direction peak at least this sharp matches within match_deg, a blunter one "
              "within up to twice that",
              &HearingOptions::sharp_peak)
      .Number("contact_before_s", "", "s", 0.0, 10.0,
              "a sound from this long before a put-down's contact is that contact",
              &HearingOptions::contact_before_s)
      .Number("contact_after_s", "", "s", 0.0, 10.0,
              "a sound until this long after a put-down's contact is that contact",
              &HearingOptions::contact_after_s)
      .Number("memory_s", "", "s", 0.01, 60.0,
              "a sound is acted on, and the array counts as fresh, this long after its onset",
              &HearingOptions::memory_s)
      .Number("hand_history_s", "", "s", 0.1, 60.0,
              "how far back the hand's track is kept to judge a sound by where the hand was",
              &HearingOptions::hand_history_s);
  return s;
}

Schema<AssociationOptions> AssociationSchema() {
  Schema<AssociationOptions> s;
  s.Number("target_radius_m", "", "m", 0.001, 100.0,
           "detections farther than this from the approached object are another object",
           &AssociationOptions::target_radius_m)
      .Number("hand_radius_m", "", "m", 0.001, 100.0,
              "... from the hand, while it holds the object", &AssociationOptions::hand_radius_m)
      .Number("search_radius_m", "", "m", 0.001, 100.0,
              "... from where the task's object is expected, before it is localised",
              &AssociationOptions::search_radius_m);
  return s;
}

}  // namespace

class TaskDefinitionReader {
 public:
  TaskDefinitionReader(const YamlNode& root, const Vocabulary& vocabulary)
      : root_(root), vocabulary_(vocabulary) {}

  std::shared_ptr<const TaskDefinition> Read() {
    auto task = std::make_shared<TaskDefinition>();
    task_ = task.get();
    task_->file_ = root_.file();
    task_->net_ = std::make_shared<const petri::PetriNet>(petri::LoadNet(root_));
    ReadSkills();
    task_->resources_ = TaskResources::Read(root_.Get("resources"));
    names_.resources = task_->resources_.ids();
    task_->skill_of_place_ = decision::BindSkills(*task_->net_, *task_->library_);
    for (const Skill& skill : task_->library_->skills()) BindSkill(skill);
    ReadOptions();
    ReadPolicies();
    ReadNamedConditions();
    const std::vector<YamlNode> transitions = root_.Get("transitions").Elements();
    for (std::size_t t = 0; t < transitions.size(); ++t) {
      BindTransition(task_->net_->transitions()[t], transitions[t]);
    }
    return task;
  }

 private:
  // skill files or folders of *.yaml files, relative to the task file
  void ReadSkills() {
    const YamlNode skills = root_.Get("skills");
    std::vector<YamlNode> entries =
        skills.IsSequence() ? skills.Elements() : std::vector<YamlNode>{skills};
    std::vector<fs::path> files;
    for (const YamlNode& e : entries) {
      const fs::path p = e.ResolvePath(e.AsString());
      std::error_code ec;
      if (fs::is_directory(p, ec)) {
        std::vector<fs::path> in_dir;
        for (const auto& f : fs::directory_iterator(p)) {
          if (f.path().extension() == ".yaml") in_dir.push_back(f.path());
        }
        std::sort(in_dir.begin(), in_dir.end());
        files.insert(files.end(), in_dir.begin(), in_dir.end());
      } else if (fs::is_regular_file(p, ec)) {
        files.push_back(p);
      } else {
        e.Fail("'" + p.string() + "' is neither a skill file nor a folder of skill files");
      }
    }
    if (files.empty()) skills.Fail("expected at least one skill file");
    task_->library_ = std::make_shared<const SkillLibrary>(SkillLibrary::LoadFiles(files));
  }

  // the skill's resources and command targets exist, its controller and leave condition compile
  void BindSkill(const Skill& skill) {
    SkillBinding binding;
    const TaskResources& resources = task_->resources_;
    for (const ResourceColumn& column : skill.resources) {
      for (const SkillResource& r : column.cooperative) {
        const int index = ResourceIndex(skill, r.id, r.line, "resources");
        binding.reads.push_back(index);
        if (binding.camera < 0 && IsCamera(resources[index].kind)) binding.camera = index;
      }
    }
    for (const SkillCommand& c : skill.commands) {
      const int index = ResourceIndex(skill, c.resource, c.line, "commands");
      const ResourceKind kind = resources[index].kind;
      if (c.verb == "activate") binding.reads.push_back(index);
      if (c.verb == "activate" && binding.camera < 0 && IsCamera(kind)) binding.camera = index;
      if ((c.verb == "open" || c.verb == "close") && kind != ResourceKind::kGripper) {
        throw InputError(
            skill.file, c.line, skill.name + ".commands",
            "'" + c.verb + "' applies to a gripper, '" + c.resource + "' is a " + ToString(kind));
      }
      if (c.verb == "open") binding.opens_gripper = true;
    }
    const HybridMotion& hm = skill.hybrid_motion;
    ParameterSource motion;
    if (hm.set_points) motion.sections.emplace_back("set_points", *hm.set_points);
    if (hm.gains) motion.sections.emplace_back("gains", *hm.gains);
    const YamlNode controller_name(YAML::Node(hm.controller), skill.file,
                                   skill.name + ".hybrid_motion.controller");
    binding.controller = BuildAt(
        hm.line, [&] { return vocabulary_.BuildController(controller_name, motion, names_); });
    const auto* entry = vocabulary_.FindController(hm.controller);
    if (!hm.control_frame.empty() && entry && hm.control_frame != entry->frame) {
      throw InputError(skill.file, hm.control_frame_line,
                       skill.name + ".hybrid_motion.control_frame",
                       "controller '" + hm.controller + "' works in frame " + entry->frame +
                           ", not " + hm.control_frame);
    }
    const LeaveCondition& lc = skill.leave_condition;
    ParameterSource leave;
    // a condition's parameters: under `parameters:` here, inline in a guard
    if (lc.parameters) leave.sections.emplace_back("", *lc.parameters);
    const YamlNode condition_name(YAML::Node(lc.condition), skill.file,
                                  skill.name + ".leave_condition.condition");
    binding.leave =
        BuildAt(lc.line, [&] { return vocabulary_.BuildCondition(condition_name, leave, names_); });
    for (const int r : binding.leave->resources()) binding.reads.push_back(r);
    std::sort(binding.reads.begin(), binding.reads.end());
    binding.reads.erase(std::unique(binding.reads.begin(), binding.reads.end()),
                        binding.reads.end());
    task_->skills_.push_back(std::move(binding));
  }

  // A name made into a node has no line: errors about it take the skill's line.
  template <class F>
  static auto BuildAt(int line, F build) -> decltype(build()) {
    try {
      return build();
    } catch (const InputError& e) {
      if (e.line() > 0) throw;
      throw InputError(e.file(), line, e.key(), e.message());
    }
  }

  int ResourceIndex(const Skill& skill, const std::string& id, int line, const char* key) const {
    const int index = task_->resources_.IndexOf(id);
    if (index < 0) {
      throw InputError(skill.file, line, skill.name + "." + key,
                       "unknown resource '" + id + "' (the task's resources, in " + task_->file_ +
                           ", are: " + Joined(names_.resources) + ")");
    }
    return index;
  }

  void ReadOptions() {
    const YamlNode robot = root_.Get("robot");
    task_->robot_ = RobotSchema().Read({{{"", robot}}, {}, "the robot section"}, names_);
    task_->robot_.line = robot.line();
    if (const auto h = root_.Find("hearing")) {
      task_->hearing_ = HearingSchema().Read({{{"", *h}}, {}, "the hearing section"}, names_);
    }
    if (const auto a = root_.Find("association")) {
      task_->association_ =
          AssociationSchema().Read({{{"", *a}}, {}, "the association section"}, names_);
    }
  }

  void ReadPolicies() {
    task_->policies_ = {{"global", decision::DecisionPolicy::kGlobal, false, 1.0, {}, 0},
                        {"local", decision::DecisionPolicy::kLocal, false, 1.0, {}, 0},
                        {"random", decision::DecisionPolicy::kLocal, true, 1.0, {}, 0}};
    const auto policies = root_.Find("policies");
    if (!policies) return;
    for (const std::string& name : policies->Keys()) {
      const YamlNode node = policies->Get(name);
      node.ExpectKeys({"decision", "ignore"});
      // a policy is named on the command line and in summary.csv: a plain word (issue 18)
      const bool word = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
      });
      if (!word) {
        node.Fail("expected a policy name of letters, digits, '-' and '_', found " +
                  QuoteInput(name));
      }
      if (task_->FindPolicy(name)) node.Fail("the policy '" + name + "' is defined already");
      TaskPolicy policy;
      policy.name = name;
      policy.line = node.line();
      if (const auto d = node.Find("decision")) {
        policy.decision = ChoiceIndex(*d, {"local", "global"}) == 0
                              ? decision::DecisionPolicy::kLocal
                              : decision::DecisionPolicy::kGlobal;
      }
      if (const auto ignore = node.Find("ignore")) {
        for (const YamlNode& r : ignore->Elements()) {
          policy.ignored_resources.push_back(ChoiceIndex(r, names_.resources));
        }
      }
      task_->policies_.push_back(std::move(policy));
    }
  }

  void ReadNamedConditions() {
    const auto conditions = root_.Find("conditions");
    if (!conditions) return;
    for (const std::string& name : conditions->Keys()) {
      const YamlNode node = conditions->Get(name);
      if (!node.IsMap()) node.Fail("expected {condition: NAME, ...its parameters}");
      named_[name] = vocabulary_.BuildCondition(node.Get("condition"),
                                                {{{"", node}}, {"condition"}, ""}, names_);
    }
  }

  void BindTransition(const petri::Transition& transition, const YamlNode& node) {
    TransitionBinding binding;
    if (const auto guard = node.Find("guard")) {
      if (transition.guard.kind == petri::GuardKind::kEvent) {
        binding.event = vocabulary_.Event(guard->Get("event"));
      } else if (transition.guard.kind == petri::GuardKind::kCondition) {
        binding.condition = GuardCondition(*guard);
      }
    }
    if (const auto effects = node.Find("effects")) {
      for (const YamlNode& e : effects->Elements()) {
        if (e.IsScalar()) {
          binding.effects.push_back(vocabulary_.BuildEffect(e, {}, names_));
        } else {
          binding.effects.push_back(
              vocabulary_.BuildEffect(e.Get("effect"), {{{"", e}}, {"effect"}, ""}, names_));
        }
      }
    }
    task_->transitions_.push_back(std::move(binding));
  }

  // a named condition of the file, or a vocabulary condition with its parameters inline
  std::shared_ptr<const TaskCondition> GuardCondition(const YamlNode& guard) {
    const YamlNode name = guard.Get("condition");
    const auto it = named_.find(name.AsString());
    if (it != named_.end()) {
      if (guard.Keys().size() > 1) {
        guard.Fail("'" + name.AsString() +
                   "' is a condition of the file's `conditions:`; its parameters are given there");
      }
      return it->second;
    }
    return vocabulary_.BuildCondition(name, {{{"", guard}}, {"condition"}, ""}, names_);
  }

  YamlNode root_;
  const Vocabulary& vocabulary_;
  TaskDefinition* task_ = nullptr;
  ParameterNames names_;
  std::map<std::string, std::shared_ptr<const TaskCondition>> named_;
};

std::shared_ptr<const TaskDefinition> TaskDefinition::Load(const fs::path& file,
                                                           const Vocabulary& vocabulary) {
  return TaskDefinitionReader(YamlNode::LoadFile(file), vocabulary).Read();
}

std::shared_ptr<const TaskDefinition> TaskDefinition::LoadString(const std::string& text,
                                                                 const std::string& name,
                                                                 const Vocabulary& vocabulary) {
  return TaskDefinitionReader(YamlNode::LoadString(text, name), vocabulary).Read();
}

const TaskPolicy* TaskDefinition::FindPolicy(const std::string& name) const {
  for (const TaskPolicy& p : policies_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::vector<std::string> TaskDefinition::policy_names() const {
  std::vector<std::string> out;
  for (const TaskPolicy& p : policies_) out.push_back(p.name);
  return out;
}

}  // namespace kitchensim::control
