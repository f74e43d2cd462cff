#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli/scenario.h"
#include "common/json_writer.h"

namespace kitchensim::cli {

/// What decides an episode besides the scenario: its seed, policy, duration and the values its
/// random draws took.
struct EpisodeIdentity {
  std::uint64_t seed = 0;
  std::string policy;  ///< as resolved (the scenario's task policy when not overridden)
  double duration_s = 0.0;
  std::vector<std::pair<std::string, double>> draws;
};

/// The policy an episode runs under: `requested`, or for `none` (or nothing) the task's own
/// policy; `none` for a scenario without a task.
std::string ResolvedPolicy(const Scenario& scenario, const std::string& requested);

/// Every file an episode of the scenario reads: the scenario, its scene and included scene
/// files, meshes and textures, robot URDFs and their meshes, the task net, skill files, rule
/// bases, the object catalogue, the microphone array and the sound classifier. Sorted, unique.
std::vector<std::filesystem::path> ScenarioInputFiles(const Scenario& scenario);

/// Writes the episode's complete resolved configuration as one JSON object: every setting in
/// force after defaults (physics, control, scene and robots, cameras with intrinsics and
/// noise, disturbances as written and their draws, the task with its skills and rule bases,
/// the acoustics), and every input file with its SHA-256. Files are named relative to the
/// scenario's folder, so that the same tree gives the same object wherever it is checked out.
void WriteResolvedConfiguration(JsonWriter& w, const Scenario& scenario,
                                const EpisodeIdentity& episode);

/// SHA-256 of the resolved configuration's JSON text: two episodes with the same hash ran the
/// same inputs with the same seed, policy and draws.
std::string ConfigurationHash(const Scenario& scenario, const EpisodeIdentity& episode);

}  // namespace kitchensim::cli
