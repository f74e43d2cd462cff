#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "common/random.h"
#include "common/yaml_node.h"
#include "sim/disturbances/random_value.h"
#include "sim/disturbances/sensor_faults.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

class PhysicsWorld;

/// The disturbances a scenario asks for, as written (model). Format, a list of one-key maps:
///   - drop:   {node: N, time: T, pose: P, velocity: [vx, vy, vz], angular_velocity: [..]}
///             a dynamic prop is put at pose P (world) at time T with that velocity
///   - spawn:  {node: N, time: T, pose: P, velocity: [..], angular_velocity: [..]}
///             like drop, but N is absent from the world until T
///   - move:   {node: N, waypoints: [{time: T, pose: P}, ...]}
///             a kinematic node follows timed waypoints (linear in position, slerp in rotation)
///   - light:  {keyframes: [{time: T, level: L}, ...]}   light level, 1 = nominal, linear between
///   - sensor_off:  {sensor: S, from: T1, to: T2}        the sensor's link is down in [T1, T2)
///                  (S = gripper: the gripper's drive faults and springs open)
///   - sensor_drop: {sensor: S, probability: p, from: T1, to: T2}   each sample lost with p
/// Every number may be random (see RandomScalar), drawn once per episode.
struct DisturbanceSpecs {
  struct Drop {
    int node = -1;
    bool spawn = false;
    RandomScalar time;
    RandomPose pose;
    std::array<RandomScalar, 3> velocity{};
    std::array<RandomScalar, 3> angular_velocity{};
  };
  struct Waypoint {
    RandomScalar time;
    RandomPose pose;
  };
  struct Move {
    int node = -1;
    std::vector<Waypoint> waypoints;
  };
  struct LightKey {
    RandomScalar time;
    RandomScalar level;
  };
  struct SensorOff {
    std::string sensor;
    RandomScalar from, to;
  };
  struct SensorDrop {
    std::string sensor;
    RandomScalar probability, from, to;
  };
  std::vector<Drop> drops;
  std::vector<Move> moves;
  std::vector<LightKey> light;
  std::vector<SensorOff> sensor_off;
  std::vector<SensorDrop> sensor_drop;
};

/// Reads the `disturbances` list of a scenario. Nodes are checked against the scene (a drop
/// needs a dynamic body, a move a kinematic one), sensors against `sensor_names`.
/// @throws InputError with file, line and key for every problem.
DisturbanceSpecs ReadDisturbances(const YamlNode& list, const Scene& scene,
                                  const std::vector<std::string>& sensor_names);

/// A disturbance that happened, for events.csv.
struct DisturbanceRecord {
  double time_s = 0.0;
  std::string kind;     ///< drop, spawn, move_start, move_end, light, sensor_off, ...
  std::string subject;  ///< node or sensor
  /// the light level; NaN (none) otherwise
  double value = std::numeric_limits<double>::quiet_NaN();
  /// where it happened (a drop's pose, a waypoint); NaN for light and sensor faults
  Eigen::Vector3d p_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// One episode's disturbances with every random number drawn (state).
class DisturbanceSchedule {
 public:
  /// Draws every random value from `random` in file order.
  DisturbanceSchedule(const DisturbanceSpecs& specs, RandomStream random);

  /// Takes spawned props out of the world until their time. Call once before the first step.
  void Begin(PhysicsWorld& world);
  /// Applies everything due before the step that ends at `t_next_s`: drops and spawns whose
  /// time has come, kinematic targets for t_next_s. Returns what happened, for the event log.
  std::vector<DisturbanceRecord> BeforeStep(PhysicsWorld& world, double t_next_s);

  /// Light level at time t (1 = nominal).
  double LightLevel(double t_s) const;
  const SensorFaults& faults() const { return faults_; }
  /// Every drawn value by a readable name (e.g. `drop[0].time`), for run.json.
  const std::vector<std::pair<std::string, double>>& sampled() const { return sampled_; }

 private:
  struct Drop {
    int node;
    bool spawn;
    double time;
    Eigen::Isometry3d X_WN;
    Eigen::Vector3d v_W, w_W;
    bool done = false;
  };
  struct Move {
    int node;
    std::vector<std::pair<double, Eigen::Isometry3d>> waypoints;
    bool started = false, ended = false;
  };
  std::vector<Drop> drops_;
  std::vector<Move> moves_;
  std::vector<std::pair<double, double>> light_;  ///< (time, level), time-sorted
  std::vector<std::pair<std::string, SensorFaults::Interval>> off_;
  std::vector<bool> off_reported_start_, off_reported_end_;
  SensorFaults faults_;
  std::vector<std::pair<std::string, double>> sampled_;
  std::size_t light_reported_ = 0;
};

}  // namespace kitchensim::sim
