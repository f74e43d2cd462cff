#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/yaml_node.h"
#include "control/fuzzy/rule_base.h"

namespace kitchensim::control {

/// What the affinity of eq. (4) compares. Both kinds are "lower is better", so that the
/// a-priori optimal skill is the one with the smallest value and eq. (4) yields a in (1 - k, 1].
enum class ComparisonKind {
  kTime,      ///< expected execution time [s]
  kAccuracy,  ///< expected positional error [m]
};

/// The comparison parameter p of eq. (4) with the skill's gain k.
struct ComparisonParameter {
  ComparisonKind kind = ComparisonKind::kTime;
  double value = 0.0;  ///< p_i, > 0 (seconds or metres)
  double gain = 1.0;   ///< k in [0, 1]
};

/// One resource of the matrix of eq. (7): a sensor, tool or object the skill relies on.
/// Its quality q comes from a fuzzy rule base fed with the resource's measurement features,
/// or is a constant (the paper takes the object's and the arm's efficiency as 1).
struct SkillResource {
  std::string id;  ///< the resource id the episode runner reports readings under
  std::shared_ptr<const fuzzy::RuleBase> rule_base;  ///< null: the quality is `quality`
  std::string rule_base_path;                        ///< as resolved, for messages and traces
  double quality = 1.0;                              ///< constant quality in [0, 1]
  int line = 0;                                      ///< where it is written
};

/// One column of eq. (7): cooperative resources providing the same kind of measurement; the
/// column's efficiency is the maximum over its rows.
struct ResourceColumn {
  std::string name;
  std::vector<SkillResource> cooperative;
};

/// HM of eq. (1): what the continuous control needs to run the skill. The controller is a name
/// of the task vocabulary (control/task/vocabulary.h); its set-points and gains are typed
/// parameters the vocabulary checks when a task binds the skill, so they are kept here as written.
struct HybridMotion {
  std::string controller;     ///< the control law by name
  std::string control_frame;  ///< the frame the controller works in, as the file states it
                              ///< (checked against the controller's own); empty when not stated
  std::optional<YamlNode> set_points;  ///< `set_points:` as written (SI units, names carry others)
  std::optional<YamlNode> gains;       ///< `gains:` as written
  int line = 0;                        ///< of the controller's name
  int control_frame_line = 0;
};

/// lambda of eq. (1): a condition of the task vocabulary with its parameters as written.
struct LeaveCondition {
  std::string condition;
  std::optional<YamlNode> parameters;
  std::optional<YamlNode> node;  ///< the whole `leave_condition:` map, for messages
  int line = 0;
};

/// One command of tau: a verb applied to a resource when the skill starts.
struct SkillCommand {
  /// activate: the skill reads the resource's measurements (a corrective move watches a camera);
  /// open, close: the gripper opens or closes as the skill starts
  std::string verb;
  std::string resource;
  int line = 0;
};

/// Bounds and steps of the memory factor m of eq. (6). See MemoryFactor for the defaults and
/// the reasons for them.
struct MemoryFactorConfig {
  double initial = 1.0;
  double minimum = 0.5;
  double maximum = 1.0;
  double abort_step = 0.1;     ///< subtracted when a run of the skill is aborted
  double success_step = 0.05;  ///< added when a run of the skill succeeds
};

/// A Primitive Skill PS = {HM, tau, lambda, E, a} (eq. 2), the model part: E and a are computed
/// from it (eqs. 4 to 7), the per-episode memory factor lives in SkillState.
struct Skill {
  std::string name;
  std::vector<std::string> goals;  ///< the goal set; the first one is the skill's primary goal
  ComparisonParameter comparison;
  std::optional<double> affinity_override;  ///< a configured affinity replaces eq. (4)
  std::vector<ResourceColumn> resources;    ///< the columns of eq. (7), complementary
  HybridMotion hybrid_motion;
  LeaveCondition leave_condition;
  std::vector<SkillCommand> commands;
  MemoryFactorConfig memory;
  /// A run held longer than this fails the task with "timeout in <skill>" (none: only the
  /// episode's time limit ends it) [s].
  std::optional<double> timeout_s;
  std::string file;  ///< where it was defined
  int line = 0;
};

const char* ToString(ComparisonKind kind);

}  // namespace kitchensim::control
