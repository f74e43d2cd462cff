#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cli/scenario.h"
#include "cli/sweep/sweep_spec.h"
#include "sim/scene/mesh_loader.h"

namespace kitchensim::cli {

/// One episode of a sweep with its parameters drawn (shared by all its policies: paired).
struct EpisodeDraw {
  std::int64_t index = 0;
  std::uint64_t seed = 0;           ///< DeriveSeed(sweep seed, index): nothing else
  std::vector<std::string> values;  ///< per spec parameter, the YAML scalar text set
};

/// Draws episode `index`. Random parameters come from streams derived from the episode seed by
/// parameter path, so adding a parameter never shifts another's draws. Grid parameters form a
/// Cartesian product walked by the episode index, the first grid parameter fastest: with grids
/// of sizes n1, n2, episode k takes value (k mod n1) of the first and (k / n1 mod n2) of the
/// second, so `episodes` = n1 * n2 * r gives r episodes per grid cell.
EpisodeDraw DrawEpisode(const SweepSpec& spec, std::int64_t index);

/// The base scenario (loaded once, its scene shared read-only) and its YAML text, from which an
/// episode's scenario is made by setting the drawn values in the tree and loading it with the
/// normal scenario loader: every key is sweepable and validated as usual, and only what the
/// parameters change is loaded again (the scene only when `scene` itself is swept).
class ScenarioTemplate {
 public:
  /// @throws InputError from the scenario loader.
  ScenarioTemplate(const std::filesystem::path& scenario_file, sim::MeshCache& meshes);

  const Scenario& base() const { return base_; }

  /// The scenario with each parameter set to its value (parallel to spec.parameters).
  /// Thread-safe. @throws InputError when the loader rejects a value.
  Scenario Instantiate(const SweepSpec& spec, const std::vector<std::string>& values,
                       sim::MeshCache& meshes) const;

  /// Loads the scenario with each parameter at its extremes (range ends, every listed value) so
  /// that a range the scenario cannot take is reported before any episode runs.
  /// @throws InputError at the parameter's line in the sweep file.
  void CheckRanges(const SweepSpec& spec, sim::MeshCache& meshes) const;

 private:
  std::string text_;
  Scenario base_;
};

}  // namespace kitchensim::cli
