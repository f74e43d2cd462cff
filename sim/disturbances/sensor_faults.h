#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace kitchensim::sim {

/// Sensor faults of one episode: link-down intervals and random sample drops. The sensors ask;
/// the answers depend only on the episode seed, the sensor name and the sample index, so that
/// they do not change when other sensors sample more or less often.
class SensorFaults {
 public:
  struct Interval {
    double from_s = 0.0;
    double to_s = 0.0;
  };
  struct DropRule {
    double probability = 0.0;
    Interval when;
  };

  explicit SensorFaults(std::uint64_t seed = 0) : seed_(seed) {}

  void AddOff(const std::string& sensor, Interval interval) { off_[sensor].push_back(interval); }
  void AddDrop(const std::string& sensor, DropRule rule) { drops_[sensor].push_back(rule); }

  /// True while the sensor's link is down (it delivers nothing).
  bool IsDown(const std::string& sensor, double t_s) const;
  /// True when sample number `index`, taken at `t_s`, is lost.
  bool DropsSample(const std::string& sensor, double t_s, std::uint64_t index) const;

 private:
  std::uint64_t seed_;
  std::map<std::string, std::vector<Interval>> off_;
  std::map<std::string, std::vector<DropRule>> drops_;
};

}  // namespace kitchensim::sim
