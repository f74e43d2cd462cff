#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace kitchensim::cli {

/// One step of a parameter path: a map key, or (index >= 0) a sequence element.
struct PathStep {
  std::string key;
  int index = -1;
};

/// Parses a dotted parameter path such as `disturbances[0].drop.time` or
/// `physics.solver_iterations`. Returns nothing when the text is not a path.
std::optional<std::vector<PathStep>> ParseParameterPath(const std::string& text);

/// Whether `path` names an existing node of `root` (read only: nothing is created).
bool HasPath(const YAML::Node& root, const std::vector<PathStep>& path);

/// Replaces the node at `path` (which must exist) with the plain scalar `value`, so that a
/// random value written as `{uniform: [..]}` in the scenario becomes the sampled number.
void SetAtPath(YAML::Node root, const std::vector<PathStep>& path, const std::string& value);

}  // namespace kitchensim::cli
