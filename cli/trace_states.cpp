#include "cli/trace_states.h"

#include <cmath>
#include <stdexcept>

#include "cli/episode.h"
#include "cli/physics_fault_record.h"
#include "cli/trace_columns.h"
#include "common/input_error.h"
#include "common/random.h"

namespace kitchensim::cli {

TraceStates::TraceStates(const Scenario& scenario, std::uint64_t seed, CsvTable trace,
                         std::string source)
    : scenario_(scenario),
      trace_(std::move(trace)),
      source_(std::move(source)),
      world_(*scenario.scene, scenario.physics),
      disturbances_(scenario.disturbances, RandomStream(seed).Derive("disturbances")) {
  // the episode's start: spawned bodies out of the world, robots placed (RunEpisode's order)
  disturbances_.Begin(world_);
  robots_ = sim::PlaceSceneRobots(world_);

  auto column = [this](const std::string& name) {
    const auto c = trace_.Column(name);
    if (!c) {
      throw InputError(source_, 1, name,
                       "the trace has no column " + name + " that the scenario's scene needs");
    }
    return *c;
  };
  const std::size_t time_column = column("time_s");
  light_column_ = column("light_level");
  const sim::Scene& scene = *scenario.scene;
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    const sim::SceneNode& n = scene.node(i);
    if (!n.body || n.body->type == sim::BodySpec::Type::kStatic) continue;
    const auto names = PoseColumnNames(n.name);
    BodyColumns b;
    b.node = i;
    b.kinematic = n.body->type == sim::BodySpec::Type::kKinematic;
    b.first = column(names[0]);
    for (std::size_t k = 1; k < names.size(); ++k) {
      if (column(names[k]) != b.first + k) {
        throw InputError(source_, 1, names[k],
                         "expected the pose columns of " + n.name + " side by side, x_m to qz");
      }
    }
    bodies_.push_back(b);
  }
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    std::vector<std::size_t> columns;
    for (const std::string& joint : robots_[r]->joint_names()) {
      columns.push_back(column(JointPositionColumn(scene.robots()[r], joint)));
    }
    joint_columns_.push_back(std::move(columns));
  }
  for (std::size_t row = 0; row < trace_.rows.size(); ++row) {
    times_.push_back(Number(row, time_column));
    if (!std::isfinite(times_.back()) || (row > 0 && !(times_.back() > times_[row - 1]))) {
      throw InputError(source_, trace_.lines[row], "time_s",
                       "expected increasing times, found " + trace_.rows[row][time_column]);
    }
  }
}

TraceStates::~TraceStates() = default;

double TraceStates::Number(std::size_t row, std::size_t column) const {
  return ParseCsvNumber(trace_.rows[row][column], source_, trace_.lines[row],
                        trace_.header[column]);
}

std::size_t TraceStates::RowAt(double t_s) const {
  std::size_t row = 0;
  while (row + 1 < times_.size() && times_[row + 1] <= t_s + 1e-9) ++row;
  return row;
}

WorldState TraceStates::At(std::size_t row) {
  if (row < last_row_) throw std::logic_error("TraceStates::At reads rows forward only");
  last_row_ = row;
  const double t = times_[row];
  // the disturbances that have happened by then (a spawn puts its body into the world); the
  // traced poses then take over from whatever they did
  disturbances_.BeforeStep(world_, t);
  for (const BodyColumns& b : bodies_) {
    double v[7];
    for (std::size_t k = 0; k < 7; ++k) v[k] = Number(row, b.first + k);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    X.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
    if (!X.matrix().allFinite()) continue;  // not traced at this tick
    if (b.kinematic) {
      world_.SetKinematicTarget(b.node, X);
    } else {
      world_.SetBodyState(b.node, X, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    }
  }
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    Eigen::VectorXd q = robots_[r]->positions();
    for (std::size_t j = 0; j < joint_columns_[r].size(); ++j) {
      const double value = Number(row, joint_columns_[r][j]);
      if (std::isfinite(value)) q[static_cast<int>(j)] = value;
    }
    robots_[r]->ResetPositions(q);
  }
  world_.SyncWorldPoses();

  WorldState state;
  state.time_s = t;
  state.X_WN = world_.world_poses();
  const sim::Scene& scene = *scenario_.scene;
  state.visible.assign(scene.nodes().size(), true);
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    const int owner = scene.BodyOwner(i);
    if (owner >= 0 && scene.node(owner).body->type != sim::BodySpec::Type::kStatic) {
      state.visible[static_cast<std::size_t>(i)] = world_.IsBodyEnabled(owner);
    }
  }
  const double light = Number(row, light_column_);
  state.light_level = std::isfinite(light) ? light : disturbances_.LightLevel(t);
  return state;
}

CsvTable SimulateTrace(const Scenario& scenario, double t_s, std::uint64_t seed) {
  EpisodeOverrides overrides;
  overrides.seed = seed;
  // at least one control tick: the trace's first row is the state after it
  overrides.duration_s = std::max(t_s, 1.0 / scenario.control_rate_hz);
  std::string text;
  EpisodeOutputs outputs;
  outputs.trace_text = &text;
  const EpisodeSummary summary = RunEpisode(scenario, overrides, outputs);
  // what is shown of a world whose physics broke down would mean nothing
  StopOnPhysicsFailure(summary.failure_reason, summary.sim_time_s, scenario.file.string());
  return ParseCsvTable(text, scenario.file.string() + " (simulated)");
}

}  // namespace kitchensim::cli
