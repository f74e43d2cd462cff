#include "cli/run_manifest.h"

#include "common/json_writer.h"
#include "common/version.h"

namespace kitchensim::cli {

std::string RunManifest(const Scenario& scenario, const EpisodeSummary& summary,
                        double duration_s) {
  JsonWriter w;
  w.BeginObject();
  w.Key("program").String("kitchensim");
  w.Key("version").String(kVersion);
  w.Key("scenario").String(scenario.file.string());
  w.Key("seed").Integer(static_cast<long long>(summary.seed));
  w.Key("configuration").BeginObject();
  w.Key("name").String(scenario.name);
  w.Key("scene").String(scenario.scene_file.string());
  w.Key("duration_s").Number(duration_s);
  w.Key("physics").BeginObject();
  w.Key("rate_hz").Number(scenario.physics.rate_hz);
  w.Key("solver_iterations").Integer(scenario.physics.solver_iterations);
  w.Key("impact_threshold_Ns").Number(scenario.physics.impact_threshold_Ns);
  w.Key("impact_rise_factor").Number(scenario.physics.impact_rise_factor);
  w.Key("impact_refractory_s").Number(scenario.physics.impact_refractory_s);
  w.Key("impact_min_speed_mps").Number(scenario.physics.impact_min_speed_mps);
  w.Key("collision_margin_m").Number(scenario.physics.collision_margin_m);
  w.EndObject();
  w.Key("control").BeginObject().Key("rate_hz").Number(scenario.control_rate_hz).EndObject();
  w.EndObject();
  w.Key("sampled").BeginObject();
  for (const auto& [name, value] : summary.sampled) w.Key(name).Number(value);
  w.EndObject();
  w.Key("result").BeginObject();
  w.Key("outcome").String(summary.outcome);
  w.Key("failure_reason").String(summary.failure_reason);
  w.Key("sim_time_s").Number(summary.sim_time_s);
  w.Key("physics_steps").Integer(summary.physics_steps);
  w.Key("impacts").Integer(static_cast<long long>(summary.impacts));
  w.Key("disturbances").Integer(static_cast<long long>(summary.disturbances));
  w.EndObject();
  w.EndObject();
  return w.str();
}

}  // namespace kitchensim::cli
