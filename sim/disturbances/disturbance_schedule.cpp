#include "sim/disturbances/disturbance_schedule.h"

#include <algorithm>

#include "common/message_text.h"
#include "sim/physics/physics_world.h"

namespace kitchensim::sim {
namespace {

// Valid ranges of the disturbances' numbers. An episode longer than 1e6 s (11 days) is beyond
// any scenario; 20 m/s per axis is faster than anything thrown in a kitchen and keeps a drop's
// speed below the physics monitor's limit (sim/physics/physics_monitor.h).
constexpr double kMaxTimeS = 1e6;
constexpr double kMaxDropSpeedMps = 20.0;
constexpr double kMaxDropSpinRadps = 200.0;
constexpr double kMaxLightLevel = 100.0;

// what a record does not have (a sensor fault has no place): NaN, an empty cell in events.csv
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
const Eigen::Vector3d kNowhere = Eigen::Vector3d::Constant(kNone);

int ReadNode(const YamlNode& key, const Scene& scene, BodySpec::Type required, const char* what) {
  const std::string name = key.AsString();
  auto index = scene.Find(name);
  if (!index) key.Fail("unknown node " + QuoteInput(name));
  const SceneNode& node = scene.node(*index);
  if (!node.body || node.body->type != required) {
    key.Fail("node " + QuoteInput(name) + " must have a " + what + " body");
  }
  return *index;
}

std::array<RandomScalar, 3> ZeroVector() {
  return {RandomScalar::Fixed(0), RandomScalar::Fixed(0), RandomScalar::Fixed(0)};
}

}  // namespace

DisturbanceSpecs ReadDisturbances(const YamlNode& list, const Scene& scene,
                                  const std::vector<std::string>& sensor_names) {
  DisturbanceSpecs specs;
  auto read_sensor = [&sensor_names](const YamlNode& key) {
    const std::string name = key.AsString();
    if (std::find(sensor_names.begin(), sensor_names.end(), name) == sensor_names.end()) {
      std::string known;
      for (const auto& s : sensor_names) known += (known.empty() ? "" : ", ") + s;
      key.Fail("unknown sensor " + QuoteInput(name) + " (expected one of: " + known + ")");
    }
    return name;
  };
  for (const YamlNode& entry : list.Elements()) {
    if (!entry.IsMap() || entry.size() != 1) {
      entry.Fail("expected one of drop, spawn, move, light, sensor_off, sensor_drop");
    }
    entry.ExpectKeys({"drop", "spawn", "move", "light", "sensor_off", "sensor_drop"});
    const std::string kind = entry.Keys().front();
    const YamlNode d = entry.Get(kind);
    if (kind == "drop" || kind == "spawn") {
      d.ExpectKeys({"node", "time", "pose", "velocity", "angular_velocity"});
      DisturbanceSpecs::Drop drop;
      drop.spawn = kind == "spawn";
      drop.node = ReadNode(d.Get("node"), scene, BodySpec::Type::kDynamic, "dynamic");
      drop.time = ReadRandomScalar(d.Get("time"), 0, kMaxTimeS, "s");
      drop.pose = ReadRandomPose(d.Get("pose"));
      drop.velocity = d.Has("velocity") ? ReadRandomVector3(d.Get("velocity"), -kMaxDropSpeedMps,
                                                            kMaxDropSpeedMps, "m/s")
                                        : ZeroVector();
      drop.angular_velocity = d.Has("angular_velocity")
                                  ? ReadRandomVector3(d.Get("angular_velocity"), -kMaxDropSpinRadps,
                                                      kMaxDropSpinRadps, "rad/s")
                                  : ZeroVector();
      specs.drops.push_back(drop);
    } else if (kind == "move") {
      d.ExpectKeys({"node", "waypoints"});
      DisturbanceSpecs::Move move;
      move.node = ReadNode(d.Get("node"), scene, BodySpec::Type::kKinematic, "kinematic");
      double last = -1e300;
      for (const YamlNode& w : d.Get("waypoints").Elements()) {
        w.ExpectKeys({"time", "pose"});
        DisturbanceSpecs::Waypoint wp{ReadRandomScalar(w.Get("time"), 0, kMaxTimeS, "s"),
                                      ReadRandomPose(w.Get("pose"))};
        if (wp.time.kind == RandomScalar::Kind::kFixed) {
          if (wp.time.a < last) w.Get("time").Fail("waypoint times must not decrease");
          last = wp.time.a;
        }
        move.waypoints.push_back(wp);
      }
      if (move.waypoints.empty()) d.Get("waypoints").Fail("expected at least one waypoint");
      specs.moves.push_back(move);
    } else if (kind == "light") {
      d.ExpectKeys({"keyframes"});
      for (const YamlNode& k : d.Get("keyframes").Elements()) {
        k.ExpectKeys({"time", "level"});
        // level: 1 = nominal
        DisturbanceSpecs::LightKey key{ReadRandomScalar(k.Get("time"), 0, kMaxTimeS, "s"),
                                       ReadRandomScalar(k.Get("level"), 0, kMaxLightLevel, "")};
        specs.light.push_back(key);
      }
    } else if (kind == "sensor_off") {
      d.ExpectKeys({"sensor", "from", "to"});
      DisturbanceSpecs::SensorOff off{read_sensor(d.Get("sensor")),
                                      ReadRandomScalar(d.Get("from"), 0, kMaxTimeS, "s"),
                                      ReadRandomScalar(d.Get("to"), 0, kMaxTimeS, "s")};
      if (!off.from.is_random() && !off.to.is_random() && off.to.a < off.from.a) {
        d.Get("to").Fail("expected 'to' >= 'from'");
      }
      specs.sensor_off.push_back(off);
    } else {
      d.ExpectKeys({"sensor", "probability", "from", "to"});
      DisturbanceSpecs::SensorDrop drop;
      drop.sensor = read_sensor(d.Get("sensor"));
      drop.probability = ReadRandomScalar(d.Get("probability"), 0, 1, "");
      drop.from = d.Has("from") ? ReadRandomScalar(d.Get("from"), 0, kMaxTimeS, "s")
                                : RandomScalar::Fixed(0);
      drop.to = d.Has("to") ? ReadRandomScalar(d.Get("to"), 0, kMaxTimeS, "s")
                            : RandomScalar::Fixed(kMaxTimeS);
      specs.sensor_drop.push_back(drop);
    }
  }
  return specs;
}

DisturbanceSchedule::DisturbanceSchedule(const DisturbanceSpecs& specs, RandomStream random)
    : faults_(DeriveSeed(random.seed(), "faults")) {
  auto draw = [&](const RandomScalar& r, const std::string& name) {
    const double v = r.Sample(random);
    if (r.is_random()) sampled_.emplace_back(name, v);
    return v;
  };
  auto draw_pose = [&](const RandomPose& p, const std::string& name) {
    Eigen::Vector3d xyz, rpy;
    const char* axes[3] = {"x", "y", "z"};
    const char* angles[3] = {"roll", "pitch", "yaw"};
    for (int k = 0; k < 3; ++k) xyz[k] = draw(p.xyz[k], name + "." + axes[k]);
    for (int k = 0; k < 3; ++k) rpy[k] = draw(p.rpy[k], name + "." + angles[k]);
    RandomPose fixed;
    for (int k = 0; k < 3; ++k) {
      fixed.xyz[k] = RandomScalar::Fixed(xyz[k]);
      fixed.rpy[k] = RandomScalar::Fixed(rpy[k]);
    }
    return fixed.Sample(random);
  };
  for (std::size_t i = 0; i < specs.drops.size(); ++i) {
    const auto& d = specs.drops[i];
    const std::string name =
        std::string(d.spawn ? "spawn" : "drop") + "[" + std::to_string(i) + "]";
    Drop drop{d.node, d.spawn, draw(d.time, name + ".time"), {}, {}, {}};
    drop.X_WN = draw_pose(d.pose, name + ".pose");
    for (int k = 0; k < 3; ++k) {
      drop.v_W[k] = draw(d.velocity[k], name + ".velocity[" + std::to_string(k) + "]");
      drop.w_W[k] =
          draw(d.angular_velocity[k], name + ".angular_velocity[" + std::to_string(k) + "]");
    }
    drops_.push_back(drop);
  }
  for (std::size_t i = 0; i < specs.moves.size(); ++i) {
    Move move{specs.moves[i].node, {}};
    for (std::size_t w = 0; w < specs.moves[i].waypoints.size(); ++w) {
      const auto& wp = specs.moves[i].waypoints[w];
      const std::string name =
          "move[" + std::to_string(i) + "].waypoint[" + std::to_string(w) + "]";
      const double t = draw(wp.time, name + ".time");
      move.waypoints.emplace_back(t, draw_pose(wp.pose, name + ".pose"));
    }
    std::stable_sort(move.waypoints.begin(), move.waypoints.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    moves_.push_back(std::move(move));
  }
  for (std::size_t i = 0; i < specs.light.size(); ++i) {
    const std::string name = "light[" + std::to_string(i) + "]";
    const double t = draw(specs.light[i].time, name + ".time");
    light_.emplace_back(t, draw(specs.light[i].level, name + ".level"));
  }
  std::stable_sort(light_.begin(), light_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < specs.sensor_off.size(); ++i) {
    const auto& o = specs.sensor_off[i];
    const std::string name = "sensor_off[" + std::to_string(i) + "]";
    SensorFaults::Interval interval{draw(o.from, name + ".from"), draw(o.to, name + ".to")};
    faults_.AddOff(o.sensor, interval);
    off_.emplace_back(o.sensor, interval);
  }
  off_reported_start_.assign(off_.size(), false);
  off_reported_end_.assign(off_.size(), false);
  for (std::size_t i = 0; i < specs.sensor_drop.size(); ++i) {
    const auto& d = specs.sensor_drop[i];
    const std::string name = "sensor_drop[" + std::to_string(i) + "]";
    SensorFaults::DropRule rule;
    rule.probability = draw(d.probability, name + ".probability");
    rule.when = {draw(d.from, name + ".from"), draw(d.to, name + ".to")};
    faults_.AddDrop(d.sensor, rule);
  }
}

void DisturbanceSchedule::Begin(PhysicsWorld& world) {
  for (const Drop& d : drops_) {
    if (d.spawn) world.SetBodyEnabled(d.node, false);
  }
}

std::vector<DisturbanceRecord> DisturbanceSchedule::BeforeStep(PhysicsWorld& world,
                                                               double t_next_s) {
  std::vector<DisturbanceRecord> records;
  const double t_now = world.time();
  for (Drop& d : drops_) {
    // a drop fires at the start of the step that contains its time
    if (d.done || d.time >= t_next_s) continue;
    if (d.spawn) world.SetBodyEnabled(d.node, true);
    world.SetBodyState(d.node, d.X_WN, d.v_W, d.w_W);
    d.done = true;
    records.push_back({std::max(t_now, d.time), d.spawn ? "spawn" : "drop",
                       world.scene().node(d.node).name, kNone, d.X_WN.translation()});
  }
  for (Move& m : moves_) {
    const auto& wps = m.waypoints;
    // the pose at t_next: hold the first pose before it, the last after it
    Eigen::Isometry3d X = wps.front().second;
    if (t_next_s >= wps.back().first) {
      X = wps.back().second;
    } else {
      for (std::size_t k = 0; k + 1 < wps.size(); ++k) {
        if (t_next_s >= wps[k].first && t_next_s < wps[k + 1].first) {
          const double s = (t_next_s - wps[k].first) / (wps[k + 1].first - wps[k].first);
          const Eigen::Quaterniond q0(wps[k].second.linear()), q1(wps[k + 1].second.linear());
          X.linear() = q0.slerp(s, q1).toRotationMatrix();
          X.translation() =
              (1 - s) * wps[k].second.translation() + s * wps[k + 1].second.translation();
        }
      }
    }
    world.SetKinematicTarget(m.node, X);
    const std::string& name = world.scene().node(m.node).name;
    if (!m.started && t_next_s > wps.front().first && wps.size() > 1) {
      m.started = true;
      records.push_back(
          {wps.front().first, "move_start", name, kNone, wps.front().second.translation()});
    }
    if (!m.ended && t_next_s >= wps.back().first && wps.size() > 1) {
      m.ended = true;
      records.push_back(
          {wps.back().first, "move_end", name, kNone, wps.back().second.translation()});
    }
  }
  while (light_reported_ < light_.size() && light_[light_reported_].first < t_next_s) {
    records.push_back({light_[light_reported_].first, "light", "scene",
                       light_[light_reported_].second, kNowhere});
    ++light_reported_;
  }
  for (std::size_t i = 0; i < off_.size(); ++i) {
    // a drawn interval that ends before it starts is empty: the sensor never goes down
    if (off_[i].second.to_s <= off_[i].second.from_s) continue;
    if (!off_reported_start_[i] && off_[i].second.from_s < t_next_s) {
      off_reported_start_[i] = true;
      records.push_back({off_[i].second.from_s, "sensor_off", off_[i].first, kNone, kNowhere});
    }
    if (!off_reported_end_[i] && off_[i].second.to_s < t_next_s) {
      off_reported_end_[i] = true;
      records.push_back({off_[i].second.to_s, "sensor_on", off_[i].first, kNone, kNowhere});
    }
  }
  return records;
}

double DisturbanceSchedule::LightLevel(double t_s) const {
  if (light_.empty()) return 1.0;
  if (t_s <= light_.front().first) return light_.front().first <= 0 ? light_.front().second : 1.0;
  for (std::size_t k = 0; k + 1 < light_.size(); ++k) {
    if (t_s >= light_[k].first && t_s < light_[k + 1].first) {
      const double s = (t_s - light_[k].first) / (light_[k + 1].first - light_[k].first);
      return (1 - s) * light_[k].second + s * light_[k + 1].second;
    }
  }
  return light_.back().second;
}

}  // namespace kitchensim::sim
