#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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
};

/// One column of eq. (7): cooperative resources providing the same kind of measurement; the
/// column's efficiency is the maximum over its rows.
struct ResourceColumn {
  std::string name;
  std::vector<SkillResource> cooperative;
};

/// HM of eq. (1): what the continuous control needs to run the skill.
struct HybridMotion {
  std::string controller;     ///< the control law by name (the arm module resolves it)
  std::string control_frame;  ///< monogram frame letter(s) the set-points are expressed in
  std::string target;         ///< optional symbolic target, e.g. "object_estimate"
  std::map<std::string, std::vector<double>> set_points;  ///< SI units, names carry others
  std::map<std::string, double> gains;
};

/// lambda of eq. (1): a named predicate the episode runner evaluates, with its parameters.
struct LeaveCondition {
  std::string condition;
  std::map<std::string, double> parameters;
};

/// One command of tau: a verb applied to a resource when the skill starts.
struct SkillCommand {
  std::string verb;  ///< activate, deactivate, open, close, start, stop, reset
  std::string resource;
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
  std::string file;  ///< where it was defined
  int line = 0;
};

const char* ToString(ComparisonKind kind);

}  // namespace kitchensim::control
