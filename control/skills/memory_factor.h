#pragma once

#include <algorithm>

#include "control/skills/skill.h"

namespace kitchensim::control {

/// The memory factor m of eq. (6): per-episode state of one skill. An aborted run (the skill
/// left before its goal was reached) lowers m by a step, a successful run raises it, and m stays
/// in [minimum, maximum].
///
/// Defaults (MemoryFactorConfig): initial 1, range [0.5, 1], abort -0.1, success +0.05.
/// - initial = maximum = 1: an untried skill is trusted exactly as its resources say, which is
///   what the paper's case study shows (utilities are affinity times resource efficiency), and
///   E stays in [0, 1] so that the global decision's arc weights 1 - E*a are never negative.
/// - minimum 0.5: memory discounts a skill but never outweighs its sensors; a skill that failed
///   often still wins when the alternatives' resources are failing (E*a below half of its own).
/// - abort step twice the success step: after a failure the skill needs two successes to regain
///   its standing, so one lucky run does not erase it, while five aborts in a row reach the floor.
class MemoryFactor {
 public:
  /// @throws std::invalid_argument unless 0 <= minimum <= initial <= maximum <= 1 and steps >= 0.
  explicit MemoryFactor(const MemoryFactorConfig& config = {});

  double value() const { return value_; }
  void OnAbort();
  void OnSuccess();
  void Reset() { value_ = config_.initial; }
  /// A value carried over (clamped to [minimum, maximum]).
  void Set(double value) { value_ = std::clamp(value, config_.minimum, config_.maximum); }

 private:
  MemoryFactorConfig config_;
  double value_;
};

/// @throws std::invalid_argument when `config` breaks the bounds MemoryFactor documents.
void ValidateMemoryFactorConfig(const MemoryFactorConfig& config);

}  // namespace kitchensim::control
