#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/sweep/parameter_path.h"

namespace kitchensim::cli {

/// How one sweep parameter is drawn per episode.
struct Distribution {
  enum class Kind { kUniform, kNormal, kLogUniform, kIntegers, kChoice, kGrid };
  Kind kind = Kind::kUniform;
  double lo = 0.0;  ///< uniform, log-uniform, integers: the range; normal: truncation bounds
  double hi = 0.0;
  double mean = 0.0;                ///< normal
  double stddev = 0.0;              ///< normal
  std::vector<std::string> values;  ///< choice, grid: YAML scalar text of each value
};

/// A parameter of the base scenario that the sweep varies.
struct SweepParameter {
  std::string path;  ///< as written: `disturbances[0].drop.time`
  std::vector<PathStep> steps;
  Distribution distribution;
  int line = 0;          ///< line in the sweep file, for messages
  bool numeric = false;  ///< every value a number (binned by rank in aggregate.csv)
};

/// The most episodes a sweep may have.
inline constexpr std::int64_t kMaxEpisodes = 10'000'000;

/// A Monte-Carlo sweep (model). Format (YAML):
///   name: text                              optional
///   scenario: ../scenarios/default.yaml     the base scenario, relative to this file
///   episodes: 200                           1 to kMaxEpisodes
///   seed: 1                                 the sweep seed, 0 to 2^64 - 1; episode k's seed is
///                                           DeriveSeed(seed, k)
///   policies: [none]                        compared paired, on the same draws; see
///                                           PolicyNames(scenario)
///   parameters:                             keyed by dotted path in the scenario, in file order
///     duration_s: {uniform: [0.5, 1.0]}
///     disturbances[0].drop.time: {normal: {mean: 1.5, stddev: 0.2, min: 1, max: 2}}
///     physics.impact_threshold_Ns: {log_uniform: [0.001, 0.1]}
///     physics.solver_iterations: {integers: [5, 30]}       inclusive
///     scene: {choice: [a.yaml, b.yaml]}                     uniform among the values
///     physics.rate_hz: {grid: [120, 240, 480]}              grid: see DrawEpisode
struct SweepSpec {
  std::filesystem::path file;
  std::string text;  ///< the file as read, kept in sweep.json so that replay and merge re-read it
  std::string name;
  std::filesystem::path scenario;
  std::int64_t episodes = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> policies;
  std::vector<int> policy_lines;  ///< where each policy is named (0 for the implied "none")
  std::vector<SweepParameter> parameters;
};

/// Parses a sweep. Parameter paths are checked against the base scenario's YAML tree.
/// @param file names the sweep file for messages and for resolving the scenario path.
/// @throws InputError with file, line and key: an unknown key or policy, a parameter path absent
///         from the base scenario, min above max, fewer than 1 episode, ...
SweepSpec ParseSweepSpec(const std::string& text, const std::filesystem::path& file);
/// Reads and parses a sweep file. @throws InputError.
SweepSpec LoadSweepSpec(const std::filesystem::path& file);

}  // namespace kitchensim::cli
