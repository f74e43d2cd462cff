#pragma once

#include <map>
#include <string>
#include <vector>

#include "control/fuzzy/rule_base.h"
#include "control/skills/memory_factor.h"
#include "control/skills/skill_library.h"

namespace kitchensim::control {

/// What the episode runner knows about one resource at a control tick.
struct ResourceReading {
  bool link_up = false;  ///< communication between sensor and robot works
  bool fresh = false;    ///< a new measurement arrived within the configured number of ticks
  /// Quality features of the latest measurement by rule-base input name (e.g. illumination,
  /// noise, range for a camera); features the rule base does not use are ignored. A feature
  /// that is not finite (NaN: perception could not tell) makes the quality unknown, and an
  /// unknown quality counts as 0 (ResourceEfficiency).
  fuzzy::FuzzyValues features;
};

/// Readings by resource id. A resource without a reading is unavailable (av = 0): a sensor that
/// reports nothing cannot be relied on.
using ResourceReadings = std::map<std::string, ResourceReading>;

/// Eq. (5) for one resource of one skill at one tick.
struct ResourceEvaluation {
  std::string id;
  bool available = false;   ///< av
  double quality = 0.0;     ///< q in [0, 1]; NaN when unavailable (not evaluated)
  double efficiency = 0.0;  ///< E_k = av * q
};

/// Eqs. (4) to (7) for one skill at one tick: what the decision unit compares and the trace
/// records.
struct SkillUtility {
  std::string skill;
  double memory_factor = 1.0;                 ///< m
  double efficiency = 0.0;                    ///< E of eq. (6)
  double affinity = 0.0;                      ///< a of eq. (4) for the skill's primary goal
  double utility = 0.0;                       ///< E * a of eq. (8)
  std::vector<ResourceEvaluation> resources;  ///< column by column, row by row
};

/// The per-episode state of a SkillLibrary: memory factors and private fuzzy engines. One per
/// episode (and so per thread); the library it refers to must outlive it.
class SkillState {
 public:
  explicit SkillState(const SkillLibrary& library);

  /// Every skill's E, a and E*a from this tick's readings, indexed like library.skills(). Each
  /// (resource, rule base) pair is evaluated once per call even when several skills use it.
  /// @throws InputError when an available resource lacks a feature its rule base needs.
  const std::vector<SkillUtility>& Evaluate(const ResourceReadings& readings);
  /// The result of the last Evaluate().
  const std::vector<SkillUtility>& utilities() const { return utilities_; }

  /// A run of the skill was aborted before its goal: its memory factor decreases.
  void OnAbort(std::size_t skill_index) { memory_.at(skill_index).OnAbort(); }
  /// A run of the skill succeeded: its memory factor increases.
  void OnSuccess(std::size_t skill_index) { memory_.at(skill_index).OnSuccess(); }
  double memory_factor(std::size_t skill_index) const { return memory_.at(skill_index).value(); }
  /// Sets a skill's memory factor (carried over from an earlier episode), clamped to its bounds.
  void SetMemoryFactor(std::size_t skill_index, double value) {
    memory_.at(skill_index).Set(value);
  }

  const SkillLibrary& library() const { return *library_; }

 private:
  // One evaluated quantity per distinct (resource id, rule base) pair.
  struct Slot {
    std::string resource;
    int evaluator = -1;  // index into evaluators_, -1 for a constant quality
    double constant_quality = 1.0;
    ResourceEvaluation result;
  };

  const SkillLibrary* library_;
  std::vector<MemoryFactor> memory_;
  std::vector<fuzzy::RuleBaseEvaluator> evaluators_;  // parallel to library.rule_bases()
  std::vector<Slot> slots_;
  std::vector<std::vector<std::vector<int>>> slot_of_;  // [skill][column][row] -> slot index
  std::vector<SkillUtility> utilities_;
  std::vector<std::vector<double>> columns_scratch_;
};

/// True when a measurement taken at `measurement_time_s` is fresh at `now_s`: not older than
/// `max_age_s` (the paper's "no new measurement in the last n time steps" with n * dt).
bool IsFresh(double measurement_time_s, double now_s, double max_age_s);

}  // namespace kitchensim::control
