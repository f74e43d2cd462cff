#include "control/skills/affinity.h"

#include <algorithm>
#include <stdexcept>

namespace kitchensim::control {

double Affinity(double p_i, double p_opt, double gain) {
  if (!(p_i > 0.0) || !(p_opt > 0.0)) {
    throw std::invalid_argument("Affinity: comparison parameters must be positive");
  }
  if (!(gain >= 0.0 && gain <= 1.0)) throw std::invalid_argument("Affinity: gain outside [0, 1]");
  return 1.0 - gain * (p_i - p_opt) / std::max(p_i, p_opt);
}

double Affinity(const std::vector<std::string>& goal_set, const std::string& goal, double p_i,
                double p_opt, double gain) {
  if (std::find(goal_set.begin(), goal_set.end(), goal) == goal_set.end()) return 0.0;
  return Affinity(p_i, p_opt, gain);
}

}  // namespace kitchensim::control
