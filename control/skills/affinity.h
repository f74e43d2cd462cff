#pragma once

#include <string>
#include <vector>

namespace kitchensim::control {

/// Eq. (4) for a skill whose goal set contains the goal:
///   a_i = 1 - k * (p_i - p_opt) / max(p_i, p_opt)
/// with p the comparison parameter (lower is better: time [s], positional error [m]) and p_opt
/// the value of the a-priori optimal skill for that goal.
/// @param p_i the skill's comparison value, > 0.
/// @param p_opt the optimal skill's comparison value, > 0.
/// @param gain k, in [0, 1].
/// @return a in [1 - k, 1] when p_i >= p_opt; exactly 1 for the optimal skill.
/// @throws std::invalid_argument when p_i or p_opt is not positive or k is outside [0, 1].
double Affinity(double p_i, double p_opt, double gain);

/// Eq. (4) including its first case: 0 when `goal` is not in `goal_set`.
double Affinity(const std::vector<std::string>& goal_set, const std::string& goal, double p_i,
                double p_opt, double gain);

}  // namespace kitchensim::control
