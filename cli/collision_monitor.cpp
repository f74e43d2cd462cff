#include "cli/collision_monitor.h"

#include <algorithm>

namespace kitchensim::cli {

CollisionMonitor::CollisionMonitor(double threshold_N, std::string task_object)
    : threshold_N_(threshold_N), task_object_(std::move(task_object)) {}

std::vector<Collision> CollisionMonitor::Update(double time_s,
                                                const std::vector<sim::RobotContact>& contacts,
                                                const std::vector<sim::PadReading>& pads) {
  std::vector<Collision> began;
  std::set<std::pair<std::string, std::string>> now;
  for (const sim::RobotContact& c : contacts) {
    const bool held = std::any_of(pads.begin(), pads.end(),
                                  [&](const sim::PadReading& p) { return p.touching == c.node; });
    if (c.tool && (c.node == task_object_ || held)) continue;
    const auto key = std::make_pair(c.link, c.node);
    const bool was = in_contact_.count(key) > 0;
    if (c.normal_force_N >= (was ? 0.5 * threshold_N_ : threshold_N_)) now.insert(key);
    if (!was && c.normal_force_N >= threshold_N_) {
      began.push_back({time_s, c.link, c.node, c.normal_force_N});
      ++count_;
    }
    if (was || c.normal_force_N >= threshold_N_) {
      max_force_N_ = std::max(max_force_N_, c.normal_force_N);
    }
  }
  in_contact_ = std::move(now);
  return began;
}

}  // namespace kitchensim::cli
