#include "cli/sweep/sweep_manifest.h"

#include "cli/sweep/episode_draw.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/json_writer.h"
#include "common/version.h"
#include "common/yaml_node.h"

namespace kitchensim::cli {

std::string SweepManifest(const SweepSpec& spec) {
  JsonWriter w;
  w.BeginObject();
  w.Key("program").String("kitchensim");
  w.Key("version").String(kVersion);
  w.Key("sweep_file").String(std::filesystem::absolute(spec.file).lexically_normal().string());
  w.Key("spec").String(spec.text);
  w.Key("name").String(spec.name);
  w.Key("scenario").String(spec.scenario.string());
  w.Key("seed").Integer(static_cast<long long>(spec.seed));
  w.Key("episodes").Integer(spec.episodes);
  w.Key("policies").BeginArray();
  for (const std::string& p : spec.policies) w.String(p);
  w.EndArray();
  w.Key("parameters").BeginArray();
  for (const SweepParameter& p : spec.parameters) w.String(p.path);
  w.EndArray();
  // episode k's seed is DeriveSeed(seed, k); listed so that any episode is reproducible by hand
  w.Key("episode_seeds").BeginArray();
  for (std::int64_t k = 0; k < spec.episodes; ++k) {
    w.String(std::to_string(DrawEpisode(spec, k).seed));
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

SweepSpec ReadSweepManifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "sweep.json";
  const YamlNode root = YamlNode::LoadString(ReadFile(file), file.string());
  if (!root.IsMap()) root.Fail("expected a sweep.json object");
  return ParseSweepSpec(root.Get("spec").AsString(), root.Get("sweep_file").AsString());
}

}  // namespace kitchensim::cli
