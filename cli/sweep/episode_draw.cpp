#include "cli/sweep/episode_draw.h"

#include <algorithm>
#include <cmath>

#include "cli/episode.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"
#include "common/random.h"
#include "common/yaml_node.h"

namespace kitchensim::cli {
namespace {

std::string Draw(const Distribution& d, RandomStream& random) {
  using Kind = Distribution::Kind;
  switch (d.kind) {
    case Kind::kUniform:
      return FormatDouble(d.lo == d.hi ? d.lo : random.Uniform(d.lo, d.hi));
    case Kind::kLogUniform:
      return FormatDouble(d.lo == d.hi ? d.lo
                                       : std::exp(random.Uniform(std::log(d.lo), std::log(d.hi))));
    case Kind::kIntegers:
      return std::to_string(
          random.Integer(static_cast<std::int64_t>(d.lo), static_cast<std::int64_t>(d.hi)));
    case Kind::kNormal: {
      // truncated by rejection; the spec keeps the bounds within 4 sigma so this ends quickly,
      // and the cap only guards the degenerate case of a zero-width window
      for (int attempt = 0; attempt < 100000; ++attempt) {
        const double v = random.Normal(d.mean, d.stddev);
        if (v >= d.lo && v <= d.hi) return FormatDouble(v);
      }
      return FormatDouble(std::clamp(d.mean, d.lo, d.hi));
    }
    case Kind::kChoice:
      return d.values[static_cast<std::size_t>(
          random.Integer(0, static_cast<std::int64_t>(d.values.size()) - 1))];
    case Kind::kGrid:
      break;  // drawn from the index, not at random
  }
  return {};
}

}  // namespace

EpisodeDraw DrawEpisode(const SweepSpec& spec, std::int64_t index) {
  EpisodeDraw draw;
  draw.index = index;
  draw.seed = DeriveSeed(spec.seed, static_cast<std::uint64_t>(index));
  const RandomStream episode(draw.seed);
  std::int64_t cell = index;
  for (const SweepParameter& p : spec.parameters) {
    if (p.distribution.kind == Distribution::Kind::kGrid) {
      const auto n = static_cast<std::int64_t>(p.distribution.values.size());
      draw.values.push_back(p.distribution.values[static_cast<std::size_t>(cell % n)]);
      cell /= n;
    } else {
      RandomStream random = episode.Derive("sweep/" + p.path);
      draw.values.push_back(Draw(p.distribution, random));
    }
  }
  return draw;
}

ScenarioTemplate::ScenarioTemplate(const std::filesystem::path& scenario_file,
                                   sim::MeshCache& meshes)
    : text_(ReadFile(scenario_file)),
      base_(LoadScenario(YamlNode::LoadString(text_, scenario_file.string()), meshes)) {}

Scenario ScenarioTemplate::Instantiate(const SweepSpec& spec,
                                       const std::vector<std::string>& values,
                                       sim::MeshCache& meshes) const {
  // parse the text again rather than clone the tree: a parsed tree keeps its line numbers
  const YamlNode root = YamlNode::LoadString(text_, base_.file.string());
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    SetAtPath(root.raw(), spec.parameters[i].steps, values[i]);
  }
  return LoadScenario(root, meshes, &base_);
}

void ScenarioTemplate::CheckRanges(const SweepSpec& spec, sim::MeshCache& meshes) const {
  const std::vector<std::string> known = PolicyNames(base_);
  for (std::size_t i = 0; i < spec.policies.size(); ++i) {
    if (std::find(known.begin(), known.end(), spec.policies[i]) != known.end()) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(spec.file.string(), spec.policy_lines[i], "policies",
                     "unknown policy '" + spec.policies[i] + "': the scenario's task has " + list);
  }
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const SweepParameter& p = spec.parameters[i];
    std::vector<std::string> extremes = p.distribution.values;
    if (extremes.empty()) {
      extremes = {p.distribution.kind == Distribution::Kind::kIntegers
                      ? std::to_string(static_cast<std::int64_t>(p.distribution.lo))
                      : FormatDouble(p.distribution.lo),
                  p.distribution.kind == Distribution::Kind::kIntegers
                      ? std::to_string(static_cast<std::int64_t>(p.distribution.hi))
                      : FormatDouble(p.distribution.hi)};
    }
    for (const std::string& value : extremes) {
      const YamlNode root = YamlNode::LoadString(text_, base_.file.string());
      SetAtPath(root.raw(), p.steps, value);
      try {
        LoadScenario(root, meshes, &base_);
      } catch (const InputError& e) {
        throw InputError(spec.file.string(), p.line, "parameters." + p.path,
                         "value " + value + " is rejected by the scenario: " + e.what());
      }
    }
  }
}

}  // namespace kitchensim::cli
