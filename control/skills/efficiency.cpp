#include "control/skills/efficiency.h"

#include <algorithm>
#include <cmath>

namespace kitchensim::control {

double ResourceEfficiency(bool available, double quality) {
  if (!available || std::isnan(quality)) return 0.0;
  return std::clamp(quality, 0.0, 1.0);
}

double SkillEfficiency(const std::vector<std::vector<double>>& columns, double memory_factor) {
  double product = memory_factor;
  for (const std::vector<double>& column : columns) {
    double best = 0.0;
    for (double e : column) best = std::max(best, e);
    product *= best;
  }
  return product;
}

}  // namespace kitchensim::control
