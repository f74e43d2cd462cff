#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/scenario.h"
#include "cli/trace_states.h"
#include "sim/scene/mesh_loader.h"

namespace kitchensim::cli {

/// What `render` and `export` show, as the user names it:
///   - a run folder (trace.csv and run.json, as `run` and `replay` write them): the episode as
///     it ran, rebuilt from its trace (run.json names the scenario and the seed);
///   - a scenario: its episode simulated with its task (RunEpisode) to the time asked for;
///   - a scene: the scene alone, its bodies under gravity to that time, robots at zero joints.
class EpisodeView {
 public:
  /// @param until_s for a scenario: simulate this long (nothing: its whole duration).
  /// @param seed overrides a scenario's or run.json's.
  /// @throws InputError for a file that is none of the three or is invalid.
  static std::unique_ptr<EpisodeView> Open(const std::filesystem::path& file,
                                           std::optional<double> until_s,
                                           std::optional<std::uint64_t> seed,
                                           sim::MeshCache& meshes);
  ~EpisodeView();

  const sim::Scene& scene() const { return *scene_; }
  const Scenario* scenario() const { return scenario_.get(); }
  std::uint64_t seed() const { return seed_; }
  /// The rows of the episode; null for a bare scene.
  TraceStates* states() { return states_.get(); }
  /// "run folder DIR", "scenario FILE with its task" or "scene FILE", for messages.
  const std::string& description() const { return description_; }

  /// The world at t_s: the trace's row at or before it, or the scene simulated to it.
  WorldState At(double t_s);

 private:
  EpisodeView() = default;

  std::unique_ptr<Scenario> scenario_;
  std::shared_ptr<const sim::Scene> scene_;
  std::uint64_t seed_ = 1;
  std::unique_ptr<TraceStates> states_;
  std::string description_;
  std::string file_;  ///< a bare scene's, for the physics monitor's error
};

}  // namespace kitchensim::cli
