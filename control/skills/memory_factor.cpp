#include "control/skills/memory_factor.h"

#include <algorithm>
#include <stdexcept>

namespace kitchensim::control {

void ValidateMemoryFactorConfig(const MemoryFactorConfig& c) {
  if (!(0.0 <= c.minimum && c.minimum <= c.initial && c.initial <= c.maximum && c.maximum <= 1.0)) {
    throw std::invalid_argument("memory factor: expected 0 <= minimum <= initial <= maximum <= 1");
  }
  if (!(c.abort_step >= 0.0 && c.success_step >= 0.0)) {
    throw std::invalid_argument("memory factor: steps must not be negative");
  }
}

MemoryFactor::MemoryFactor(const MemoryFactorConfig& config)
    : config_(config), value_(config.initial) {
  ValidateMemoryFactorConfig(config);
}

void MemoryFactor::OnAbort() {
  value_ = std::clamp(value_ - config_.abort_step, config_.minimum, config_.maximum);
}

void MemoryFactor::OnSuccess() {
  value_ = std::clamp(value_ + config_.success_step, config_.minimum, config_.maximum);
}

}  // namespace kitchensim::control
