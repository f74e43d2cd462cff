#include "cli/sweep/sweep_spec.h"

#include <algorithm>
#include <cmath>

#include "cli/episode.h"
#include "common/csv.h"
#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/message_text.h"
#include "common/yaml_node.h"

namespace kitchensim::cli {
namespace {

// [lo, hi] from a two-number sequence, rejecting lo > hi.
void ReadRange(const YamlNode& node, Distribution& d) {
  const std::vector<double> range = node.AsDoubles(2);
  if (range[0] > range[1]) {
    node.Fail("expected [min, max] with min <= max, found min " + FormatDouble(range[0]) +
              " above max " + FormatDouble(range[1]));
  }
  d.lo = range[0];
  d.hi = range[1];
}

std::vector<std::string> ReadValues(const YamlNode& node) {
  std::vector<std::string> values;
  for (const YamlNode& v : node.Elements()) {
    if (!v.IsScalar()) v.Fail("expected a scalar value");
    values.push_back(v.AsString());
  }
  if (values.empty()) node.Fail("expected at least one value");
  return values;
}

bool IsNumber(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    return used == text.size() && std::isfinite(v);
  } catch (const std::exception&) {
    return false;
  }
}

Distribution ReadDistribution(const YamlNode& node) {
  if (!node.IsMap() || node.size() != 1) {
    node.Fail(
        "expected one of {uniform: [min, max]}, {normal: {mean, stddev, min, max}}, "
        "{log_uniform: [min, max]}, {integers: [min, max]}, {choice: [..]}, {grid: [..]}");
  }
  const std::string kind = node.Keys().front();
  const YamlNode body = node.Get(kind);
  Distribution d;
  if (kind == "uniform") {
    d.kind = Distribution::Kind::kUniform;
    ReadRange(body, d);
  } else if (kind == "log_uniform") {
    d.kind = Distribution::Kind::kLogUniform;
    ReadRange(body, d);
    if (d.lo <= 0) body.Fail("expected a positive min for a log-uniform distribution");
  } else if (kind == "integers") {
    d.kind = Distribution::Kind::kIntegers;
    ReadRange(body, d);
    if (d.lo != std::floor(d.lo) || d.hi != std::floor(d.hi)) body.Fail("expected integer bounds");
  } else if (kind == "normal") {
    d.kind = Distribution::Kind::kNormal;
    body.ExpectKeys({"mean", "stddev", "min", "max"});
    d.mean = body.Get("mean").AsDouble();
    d.stddev = body.Get("stddev").AsDoubleIn(0, 1e300);
    d.lo = body.Get("min").AsDouble();
    d.hi = body.Get("max").AsDouble();
    if (d.lo > d.hi) {
      body.Get("min").Fail("expected min <= max, found min " + FormatDouble(d.lo) + " above max " +
                           FormatDouble(d.hi));
    }
    // truncation by rejection needs the bounds to hold some of the mass
    if (d.mean < d.lo - 4 * d.stddev || d.mean > d.hi + 4 * d.stddev) {
      body.Fail("expected [min, max] within 4 standard deviations of the mean");
    }
  } else if (kind == "choice" || kind == "grid") {
    d.kind = kind == "choice" ? Distribution::Kind::kChoice : Distribution::Kind::kGrid;
    d.values = ReadValues(body);
  } else {
    node.Fail("unknown distribution " + QuoteInput(kind) +
              ": expected uniform, normal, log_uniform, integers, choice or grid");
  }
  return d;
}

}  // namespace

SweepSpec ParseSweepSpec(const std::string& text, const std::filesystem::path& file) {
  const YamlNode root = YamlNode::LoadString(text, file.string());
  if (!root.IsMap()) root.Fail("expected a sweep map with 'scenario', 'episodes', 'parameters'");
  root.ExpectKeys(
      {"name", "description", "scenario", "episodes", "seed", "policies", "parameters"});
  SweepSpec spec;
  spec.file = file;
  spec.text = text;
  spec.name = root.GetString("name", file.stem().string());
  const YamlNode scenario = root.Get("scenario");
  spec.scenario = scenario.ResolvePath(scenario.AsString());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec.scenario, ec)) {
    scenario.Fail("scenario file '" + spec.scenario.string() + "' not found");
  }
  // ten million episodes of the shortest scenario are a year of one core; the sweep keeps a
  // list of the episodes still to run, so the bound is also what keeps that list small
  spec.episodes = root.Get("episodes").AsIntIn(1, kMaxEpisodes, "episodes");
  if (auto seed = root.Find("seed")) spec.seed = seed->AsUint64();
  spec.policies = {"none"};
  spec.policy_lines = {0};
  if (auto policies = root.Find("policies")) {
    spec.policies.clear();
    spec.policy_lines.clear();
    // the names are checked against the scenario's task (ScenarioTemplate::CheckRanges)
    for (const YamlNode& p : policies->Elements()) {
      const std::string name = p.AsString();
      if (std::find(spec.policies.begin(), spec.policies.end(), name) != spec.policies.end()) {
        p.Fail("policy " + QuoteInput(name) + " is listed twice");
      }
      spec.policies.push_back(name);
      spec.policy_lines.push_back(p.line());
    }
    if (spec.policies.empty()) policies->Fail("expected at least one policy");
  }

  // parameters: each path must name a node of the base scenario as written
  const YamlNode base = YamlNode::LoadFile(spec.scenario);
  if (auto parameters = root.Find("parameters")) {
    if (!parameters->IsMap()) parameters->Fail("expected a map from scenario path to distribution");
    for (const std::string& key : parameters->Keys()) {
      const YamlNode node = parameters->Get(key);
      SweepParameter p;
      p.path = key;
      p.line = node.line();
      const auto steps = ParseParameterPath(key);
      if (!steps) node.Fail("expected a dotted scenario path such as disturbances[0].drop.time");
      p.steps = *steps;
      if (!HasPath(base.raw(), p.steps)) {
        node.Fail("parameter path " + QuoteInput(key) + " does not exist in the base scenario " +
                  spec.scenario.string());
      }
      p.distribution = ReadDistribution(node);
      const auto& values = p.distribution.values;
      p.numeric = values.empty() || std::all_of(values.begin(), values.end(), IsNumber);
      spec.parameters.push_back(std::move(p));
    }
  }
  return spec;
}

SweepSpec LoadSweepSpec(const std::filesystem::path& file) {
  return ParseSweepSpec(ReadInputFile(file, limits::kMaxTextBytes, "sweep"), file);
}

}  // namespace kitchensim::cli
