#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "control/fuzzy/rule_base.h"
#include "control/skills/skill.h"

namespace kitchensim::control {

/// The Primitive Skills of a task and the rule bases they use: the model, loaded once and
/// shared read-only. Affinities (eq. 4) are computed here at load time because they are
/// a-priori knowledge (sec. 3.2: "time independent").
///
/// A skill file (YAML) holds one skill as a map, or several under `skills:`:
///
///     skill: approach_palm_camera
///     description: free text
///     goals: [object_approached]            # goal set; the first is the primary goal
///     comparison: {parameter: accuracy, value: 0.004, gain: 1.0}   # eq. (4): p_i [m or s], k
///     affinity: 1.0                          # optional: overrides eq. (4)
///     resources:                             # eq. (7): one entry per complementary column
///       - column: localisation
///         cooperative:                       # rows of the column: same kind of measurement
///           - {resource: palm_camera, rule_base: ../fuzzy/camera_quality.fll}
///       - column: arm
///         cooperative: [{resource: arm, quality: 1.0}]   # constant quality
///     hybrid_motion:
///       controller: cartesian_servo
///       control_frame: E                     # one of W B E H C P M O
///       target: object_estimate              # optional
///       set_points: {standoff_m: 0.05, offset: [0, 0, 0.1]}
///       gains: {kp: 2.0}
///     leave_condition: {condition: target_reached, parameters: {tolerance_m: 0.01}}
///     commands: [{command: activate, resource: palm_camera}]
///     memory: {initial: 1, minimum: 0.5, maximum: 1, abort_step: 0.1, success_step: 0.05}
///
/// Rule-base paths are relative to the skill file; a rule base named by several skills is loaded
/// once.
class SkillLibrary {
 public:
  /// @throws InputError naming file, line and key for every malformed field, an unknown key,
  ///         a duplicate skill name, a rule file that does not load, or skills sharing a goal
  ///         whose comparison parameters are of different kinds (time vs accuracy).
  static SkillLibrary LoadFiles(const std::vector<std::filesystem::path>& files);
  /// Every *.yaml file of `directory`, in name order. @throws InputError as LoadFiles().
  static SkillLibrary LoadDirectory(const std::filesystem::path& directory);
  /// From texts: pairs of (YAML text, name standing in for its file). Relative rule-base paths
  /// resolve against the folder of the name.
  static SkillLibrary LoadStrings(const std::vector<std::pair<std::string, std::string>>& texts);

  const std::vector<Skill>& skills() const { return skills_; }
  /// Index of the skill called `name`, or -1.
  int IndexOf(const std::string& name) const;
  /// @throws std::out_of_range when there is no such skill.
  const Skill& Get(const std::string& name) const;

  /// The affinity of skill `index` for its primary goal (eq. 4 or the configured override).
  double affinity(std::size_t index) const { return affinities_.at(index); }
  /// Eq. (4) for any goal: 0 when the skill's goal set lacks `goal`, the override when one is
  /// configured, otherwise against the best comparison value among the skills reaching `goal`.
  double AffinityFor(std::size_t index, const std::string& goal) const;

  /// The distinct rule bases, each loaded once.
  const std::vector<std::shared_ptr<const fuzzy::RuleBase>>& rule_bases() const {
    return rule_bases_;
  }

 private:
  std::vector<Skill> skills_;
  std::vector<double> affinities_;
  std::vector<std::shared_ptr<const fuzzy::RuleBase>> rule_bases_;

  friend class SkillLibraryBuilder;
};

}  // namespace kitchensim::control
