#pragma once

#include "control/task/tick_context.h"

namespace kitchensim::control {

/// A leave condition (lambda of eq. 1) or a transition guard: a predicate over this tick's
/// measurements and the task's knowledge, built once with typed parameters (see Vocabulary) and
/// shared read-only. `place` is the skill's place for a leave condition, the transition's first
/// task input place for a guard. Evaluating a condition changes nothing.
class TaskCondition {
 public:
  virtual ~TaskCondition() = default;
  virtual bool Holds(const TickContext& tick, const PlaceContext& place) const = 0;
};

/// A transition's effect on the task's knowledge, applied when it fires, after the places it
/// enters have started their skills (for example: the carried object is now the target; count
/// this as a widened search). Built once with typed parameters; shared read-only.
class TaskEffect {
 public:
  virtual ~TaskEffect() = default;
  virtual void Apply(TickContext& tick) const = 0;
};

}  // namespace kitchensim::control
