#include "sim/disturbances/sensor_faults.h"

#include "common/random.h"

namespace kitchensim::sim {

bool SensorFaults::IsDown(const std::string& sensor, double t_s) const {
  auto it = off_.find(sensor);
  if (it == off_.end()) return false;
  for (const Interval& i : it->second) {
    if (t_s >= i.from_s && t_s < i.to_s) return true;
  }
  return false;
}

bool SensorFaults::DropsSample(const std::string& sensor, double t_s, std::uint64_t index) const {
  auto it = drops_.find(sensor);
  if (it == drops_.end()) return false;
  for (const DropRule& rule : it->second) {
    if (t_s < rule.when.from_s || t_s >= rule.when.to_s) continue;
    // one independent draw per sample, from a stream named by the sensor
    RandomStream draw(DeriveSeed(DeriveSeed(seed_, "drop/" + sensor), index));
    if (draw.Bernoulli(rule.probability)) return true;
  }
  return false;
}

}  // namespace kitchensim::sim
