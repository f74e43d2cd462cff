#include "cli/run_manifest.h"

#include "common/json_writer.h"
#include "common/version.h"

namespace kitchensim::cli {

EpisodeIdentity IdentityOf(const EpisodeSummary& summary, double duration_s) {
  return {summary.seed, summary.policy, duration_s, summary.sampled};
}

std::string RunManifest(const Scenario& scenario, const EpisodeSummary& summary,
                        double duration_s) {
  JsonWriter w;
  w.BeginObject();
  w.Key("program").String("kitchensim");
  w.Key("version").String(kVersion);
  w.Key("git_commit").String(BuildCommit());
  w.Key("scenario").String(std::filesystem::absolute(scenario.file).lexically_normal().string());
  w.Key("seed").Integer(static_cast<long long>(summary.seed));
  w.Key("policy").String(summary.policy);
  w.Key("configuration_hash").String(summary.configuration_hash);
  w.Key("configuration");
  WriteResolvedConfiguration(w, scenario, IdentityOf(summary, duration_s));
  w.Key("sampled").BeginObject();
  for (const auto& [name, value] : summary.sampled) w.Key(name).Number(value);
  w.EndObject();
  w.Key("result").BeginObject();
  w.Key("outcome").String(summary.outcome);
  w.Key("failure_reason").String(summary.failure_reason);
  w.Key("sim_time_s").Number(summary.sim_time_s);
  w.Key("physics_steps").Integer(summary.physics_steps);
  w.Key("control_ticks").Integer(summary.control_ticks);
  w.Key("impacts").Integer(static_cast<long long>(summary.impacts));
  w.Key("disturbances").Integer(static_cast<long long>(summary.disturbances));
  w.EndObject();
  w.EndObject();
  return w.str();
}

}  // namespace kitchensim::cli
