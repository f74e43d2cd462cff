#include "cli/episode.h"

#include <cmath>
#include <sstream>

#include "cli/event_log.h"
#include "cli/run_manifest.h"
#include "cli/trace_recorder.h"
#include "common/atomic_file.h"
#include "common/random.h"
#include "sim/physics/physics_world.h"

namespace kitchensim::cli {
namespace {

// Trace columns for the pose of every dynamic or kinematic node: position and quaternion.
struct PoseColumns {
  int node;
  int first_column;
};

std::vector<PoseColumns> DeclarePoseColumns(const sim::Scene& scene, TraceRecorder& trace) {
  std::vector<PoseColumns> out;
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    const sim::SceneNode& n = scene.node(i);
    if (!n.body || n.body->type == sim::BodySpec::Type::kStatic) continue;
    const int first = trace.AddColumn(n.name + "_x_m");
    for (const char* suffix : {"_y_m", "_z_m", "_qw", "_qx", "_qy", "_qz"}) {
      trace.AddColumn(n.name + suffix);
    }
    out.push_back({i, first});
  }
  return out;
}

std::string MaterialPair(const sim::ImpactEvent& e) {
  return std::string(sim::AcousticMaterialName(e.material_a)) + "/" +
         std::string(sim::AcousticMaterialName(e.material_b));
}

bool Finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

}  // namespace

EpisodeSummary RunEpisode(const Scenario& scenario, const EpisodeOverrides& overrides,
                          const EpisodeOutputs& outputs) {
  const sim::Scene& scene = *scenario.scene;
  EpisodeSummary summary;
  summary.seed = overrides.seed.value_or(scenario.seed);
  const double duration = overrides.duration_s.value_or(scenario.duration_s);
  RandomStream random(summary.seed);

  // the world and this episode's draws of the disturbances
  sim::PhysicsWorld world(scene, scenario.physics);
  sim::DisturbanceSchedule disturbances(scenario.disturbances, random.Derive("disturbances"));
  summary.sampled = disturbances.sampled();
  disturbances.Begin(world);

  TraceRecorder trace;
  const int time_column = trace.AddColumn("time_s");
  const int light_column = trace.AddColumn("light_level");
  const auto pose_columns = DeclarePoseColumns(scene, trace);
  EventLog events;

  const double control_dt = 1.0 / scenario.control_rate_hz;
  const long n_ticks = std::lround(duration * scenario.control_rate_hz);
  summary.outcome = "completed";
  for (long tick = 1; tick <= n_ticks; ++tick) {
    const double t_tick = tick * control_dt;
    // physics substeps up to this tick; contacts -> impacts; disturbances fire
    while (world.time() < t_tick - 1e-9) {
      const double t_next = world.time() + world.dt();
      for (const auto& d : disturbances.BeforeStep(world, t_next)) {
        events.Add({d.time_s, "disturbance", d.kind, d.subject, "", d.value, d.p_W, ""});
        ++summary.disturbances;
      }
      world.Step();
      for (const auto& impact : world.TakeImpacts()) {
        std::ostringstream detail;
        detail << "speed_mps=" << impact.normal_speed_mps << ";materials=" << MaterialPair(impact);
        events.Add({impact.time_s, "impact", "contact", impact.node_a, impact.node_b,
                    impact.impulse_Ns, impact.p_W, detail.str()});
        ++summary.impacts;
      }
    }
    ++summary.control_ticks;

    // one trace row per control tick
    trace.BeginRow();
    trace.Set(time_column, t_tick);
    trace.Set(light_column, disturbances.LightLevel(t_tick));
    for (const PoseColumns& pc : pose_columns) {
      const Eigen::Isometry3d& X_WN = world.world_pose(pc.node);
      if (!Finite(X_WN)) {
        summary.outcome = "failed";
        summary.failure_reason = "physics diverged: non-finite pose of " + scene.node(pc.node).name;
        break;
      }
      const Eigen::Quaterniond q(X_WN.linear());
      const double values[7] = {X_WN.translation().x(), X_WN.translation().y(),
                                X_WN.translation().z(), q.w(), q.x(), q.y(), q.z()};
      for (int k = 0; k < 7; ++k) trace.Set(pc.first_column + k, values[k]);
    }
    if (summary.outcome == "failed") break;
  }
  summary.sim_time_s = world.time();
  summary.physics_steps = world.step_count();

  if (!outputs.dir.empty()) {
    if (outputs.trace) WriteFileAtomically(outputs.dir / "trace.csv", trace.ToCsv());
    if (outputs.events) WriteFileAtomically(outputs.dir / "events.csv", events.ToCsv());
    if (outputs.run_json) {
      WriteFileAtomically(outputs.dir / "run.json", RunManifest(scenario, summary, duration));
    }
  }
  return summary;
}

}  // namespace kitchensim::cli
