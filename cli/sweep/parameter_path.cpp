#include "cli/sweep/parameter_path.h"

#include <cassert>
#include <cctype>

namespace kitchensim::cli {
namespace {

bool IsKeyChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The child of `node` at `step`, without creating it; nothing when absent (a default YAML::Node
// is a defined null, so it cannot stand for "absent").
std::optional<YAML::Node> Child(const YAML::Node& node, const PathStep& step) {
  const YAML::Node& n = node;  // const access never inserts keys
  if (step.index >= 0) {
    if (!n.IsSequence() || static_cast<std::size_t>(step.index) >= n.size()) return std::nullopt;
    return n[static_cast<std::size_t>(step.index)];
  }
  if (!n.IsMap()) return std::nullopt;
  for (const auto& kv : n) {
    if (kv.first.Scalar() == step.key) return kv.second;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::vector<PathStep>> ParseParameterPath(const std::string& text) {
  std::vector<PathStep> path;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = i;
    while (j < text.size() && IsKeyChar(text[j])) ++j;
    if (j == i) return std::nullopt;
    path.push_back({text.substr(i, j - i), -1});
    while (j < text.size() && text[j] == '[') {
      std::size_t k = j + 1;
      while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) ++k;
      if (k == j + 1 || k >= text.size() || text[k] != ']' || k - j > 7) return std::nullopt;
      path.push_back({"", std::stoi(text.substr(j + 1, k - j - 1))});
      j = k + 1;
    }
    if (j == text.size()) break;
    if (text[j] != '.' || j + 1 == text.size()) return std::nullopt;
    i = j + 1;
  }
  if (path.empty()) return std::nullopt;
  return path;
}

bool HasPath(const YAML::Node& root, const std::vector<PathStep>& path) {
  YAML::Node node = root;
  for (const PathStep& step : path) {
    const std::optional<YAML::Node> next = Child(node, step);
    if (!next) return false;
    node.reset(*next);  // rebind: operator= would assign into the tree
  }
  return true;
}

void SetAtPath(YAML::Node root, const std::vector<PathStep>& path, const std::string& value) {
  assert(!path.empty() && HasPath(root, path));
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) node.reset(*Child(node, path[i]));
  const PathStep& last = path.back();
  if (last.index >= 0) {
    node[static_cast<std::size_t>(last.index)] = value;
  } else {
    node[last.key] = value;
  }
}

}  // namespace kitchensim::cli
