#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "control/decision/decision_record.h"
#include "control/petri/net.h"
#include "control/skills/skill_library.h"
#include "control/task/task_resources.h"
#include "control/task/vocabulary.h"

namespace kitchensim::control {

/// The compiled vocabulary of one skill.
struct SkillBinding {
  std::unique_ptr<const MotionController> controller;
  std::unique_ptr<const TaskCondition> leave;  ///< lambda
  /// The camera resource the skill localises with: the first camera among its resources, else
  /// the first camera its commands activate (a corrective move watches one); -1 for none.
  int camera = -1;
  /// Resource indices of the resources its commands open (the gripper).
  bool opens_gripper = false;
};

/// The compiled guard and effects of one transition.
struct TransitionBinding {
  std::shared_ptr<const TaskCondition> condition;  ///< for a condition guard
  TaskEvent event = TaskEvent::kSound;             ///< for an event guard
  std::vector<std::unique_ptr<const TaskEffect>> effects;
};

/// The robot's names a task relies on (the task file's `robot:` section), resolved against the
/// robot's kinematic model when a scenario binds the task (TaskModel).
struct TaskRobotNames {
  std::string tcp;           ///< the tool centre point the arm controls
  std::string head_camera;   ///< the camera frame the head points at its targets
  std::string posture_link;  ///< the start posture keeps this link lowest (out of the head's view)
  double reach_m = 0.95;     ///< farthest object distance from the arm's shoulder [m]
  double max_tcp_speed_mps = 0.3;      ///< the tcp speed a motion at full speed commands [m/s]
  double head_gain = 5.0;              ///< the head's look-at rate gain [1/s]
  double gripper_open_width_m = 0.08;  ///< the gripper fully open [m]
  int start_ik_seeds = 40;             ///< inverse-kinematics seeds for the start posture
  int line = 0;
};

/// How the robot tells its own contacts from foreign sounds (an efference copy), and how long a
/// sound is acted on (the task file's `hearing:` section).
struct HearingOptions {
  double match_deg = 20.0;       ///< a direction within this angle of a sound's explains it [deg]
  double blunt_sharpness = 0.2;  ///< a direction peak blunter than this cannot tell the source
  /// A peak at least this sharp matches within match_deg; a blunter one within up to twice that.
  double sharp_peak = 0.5;
  double contact_before_s = 0.3;  ///< a sound this long before or after a put-down is its
  double contact_after_s = 0.5;   ///< contact (the contact is detected a little late) [s]
  double memory_s = 2.0;  ///< a sound is acted on (and the array fresh) this long after it [s]
  double hand_history_s = 3.0;  ///< how far back the hand's track is kept for late sounds [s]
};

/// Where perception associates detections with the task's object when no running skill says
/// otherwise (the task file's `association:` section) [m].
struct AssociationOptions {
  double target_radius_m = 0.15;  ///< around the approached object (it does not move by itself)
  double hand_radius_m = 0.15;    ///< around the hand, while it holds the object
  double search_radius_m = 0.3;   ///< around where the task's object is expected
};

/// A decision policy the CLI's --policy names: the decision rule of sec. 4.1 and the resources it
/// ignores: a fixed-sensor baseline never chooses an alternative that needs them (a skill with a
/// column of eq. 7 made of ignored resources only) while another alternative remains.
/// `global`, `local` and `random` exist for every task; the task file adds its own.
struct TaskPolicy {
  std::string name;
  decision::DecisionPolicy decision = decision::DecisionPolicy::kGlobal;
  bool random = false;           ///< skills with a camera get uniform random utilities, redrawn
  double random_period_s = 1.0;  ///< every this long [s]
  std::vector<int> ignored_resources;
  int line = 0;
};

/// A task as its file defines it (model, loaded once and shared read-only by every episode of a
/// sweep): the Petri net, the skill library with its rule bases, the resources, and the
/// vocabulary every skill and transition binds, compiled. The file is a task net
/// (control/petri/net_loader.h) with these sections beside the net's:
///
///     skills: [../skills]              skill files or folders, relative to this file (required)
///     resources: {...}                 see TaskResources
///     robot: {tcp: tcp, head_camera: head_left, posture_link: arm_link4, reach_m: 0.95}
///     hearing: {match_deg: 20}         see HearingOptions (optional)
///     association: {...}               see AssociationOptions (optional)
///     policies:                        fixed-sensor baselines (optional)
///       head-only: {decision: local, ignore: [palm_camera]}
///     conditions:                      named guard conditions (optional)
///       object_fell: {condition: sound_class, class: impact}
///
/// and, on transitions, guards with parameters and effects:
///
///     - {name: T1, from: [search], to: [recover], guard: {condition: fallen_object,
///        which: carried}, effects: [target_fallen_object, {effect: note, text: "T1"}]}
///
/// A guard's condition is one of `conditions:` or a vocabulary condition with its parameters
/// inline. Every name is checked: an unknown controller, condition, effect, event, resource,
/// place or parameter is an InputError naming file, line and key with the known names.
class TaskDefinition {
 public:
  /// @throws InputError as described above, and from the net, skill and rule-base loaders.
  static std::shared_ptr<const TaskDefinition> Load(const std::filesystem::path& file,
                                                    const Vocabulary& vocabulary);
  /// From text; `name` stands in for the file (skill paths resolve against its folder).
  static std::shared_ptr<const TaskDefinition> LoadString(const std::string& text,
                                                          const std::string& name,
                                                          const Vocabulary& vocabulary);

  const std::string& file() const { return file_; }
  const petri::PetriNet& net() const { return *net_; }
  const SkillLibrary& library() const { return *library_; }
  const TaskResources& resources() const { return resources_; }
  const SkillBinding& skill(int index) const { return skills_.at(index); }
  const TransitionBinding& transition(int index) const { return transitions_.at(index); }
  /// The library index of each place's skill (-1 for places without a skill).
  const std::vector<int>& skill_of_place() const { return skill_of_place_; }
  const TaskRobotNames& robot() const { return robot_; }
  const HearingOptions& hearing() const { return hearing_; }
  const AssociationOptions& association() const { return association_; }
  /// global, local, random, then the file's policies.
  const std::vector<TaskPolicy>& policies() const { return policies_; }
  /// The policy called `name`, or null.
  const TaskPolicy* FindPolicy(const std::string& name) const;
  std::vector<std::string> policy_names() const;

 private:
  friend class TaskDefinitionReader;
  std::string file_;
  std::shared_ptr<const petri::PetriNet> net_;
  std::shared_ptr<const SkillLibrary> library_;
  TaskResources resources_;
  std::vector<SkillBinding> skills_;
  std::vector<TransitionBinding> transitions_;
  std::vector<int> skill_of_place_;
  TaskRobotNames robot_;
  HearingOptions hearing_;
  AssociationOptions association_;
  std::vector<TaskPolicy> policies_;
};

}  // namespace kitchensim::control
