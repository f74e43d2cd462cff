#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cli/scenario.h"
#include "common/csv.h"
#include "sim/disturbances/disturbance_schedule.h"
#include "sim/physics/physics_world.h"
#include "sim/robot/robot_articulation.h"

namespace kitchensim::cli {

/// The world of an episode at one of its control ticks.
struct WorldState {
  double time_s = 0.0;
  std::vector<Eigen::Isometry3d> X_WN;  ///< every scene node's pose in the world
  std::vector<bool> visible;            ///< per node: false while its body is out of the world
  double light_level = 1.0;
};

/// An episode's world rebuilt row by row from its trace.csv (what `render` and `export` show
/// of an episode): every dynamic and kinematic body at its traced pose, every robot at its
/// traced joint positions (so links, the head and the cameras on them follow), the light at
/// its traced level; bodies that a spawn keeps out of the world until its time stay out until
/// then (the episode's disturbances are drawn again from its seed). Reads rows forward only.
class TraceStates {
 public:
  /// @param source names the trace in messages.
  /// @throws InputError when the trace lacks a column of the scene's bodies or robots, or a
  ///         cell is no number.
  TraceStates(const Scenario& scenario, std::uint64_t seed, CsvTable trace, std::string source);
  ~TraceStates();

  std::size_t rows() const { return trace_.rows.size(); }
  double time_s(std::size_t row) const { return times_[row]; }
  /// The last row at or before t_s (the state holds until the next tick), or the first row
  /// when t_s comes before it. @pre rows() > 0.
  std::size_t RowAt(double t_s) const;
  /// The world at a row. @pre row >= every row asked for before.
  WorldState At(std::size_t row);
  /// The episode's sensor faults (a camera switched off at a time).
  const sim::SensorFaults& faults() const { return disturbances_.faults(); }

 private:
  struct BodyColumns {
    int node = -1;
    bool kinematic = false;
    std::size_t first = 0;  // x; then y, z, qw, qx, qy, qz
  };
  double Number(std::size_t row, std::size_t column) const;

  const Scenario& scenario_;
  CsvTable trace_;
  std::string source_;
  std::vector<double> times_;
  std::size_t light_column_ = 0;
  std::vector<BodyColumns> bodies_;
  std::vector<std::vector<std::size_t>> joint_columns_;  // per robot, per articulation joint
  sim::PhysicsWorld world_;
  sim::DisturbanceSchedule disturbances_;
  std::vector<std::unique_ptr<sim::RobotArticulation>> robots_;
  std::size_t last_row_ = 0;
};

/// The trace of a scenario's episode with `seed` simulated to t_s (its task included), as
/// `render` and `export` take a time of a scenario: RunEpisode for that duration (at least one
/// control tick), nothing written.
CsvTable SimulateTrace(const Scenario& scenario, double t_s, std::uint64_t seed);

}  // namespace kitchensim::cli
