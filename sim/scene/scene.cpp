#include "sim/scene/scene.h"

#include <algorithm>
#include <stdexcept>

namespace kitchensim::sim {

bool SceneNode::HasTag(const std::string& tag) const {
  return std::find(tags.begin(), tags.end(), tag) != tags.end();
}

std::optional<int> Scene::Find(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

int Scene::AddNode(SceneNode node) {
  const int index = static_cast<int>(nodes_.size());
  if (node.parent >= index) throw std::logic_error("scene node parent must come first");
  if (index_.count(node.name)) throw std::logic_error("duplicate scene node " + node.name);
  Eigen::Isometry3d X_WN = node.X_PN;
  int owner = node.body ? index : -1;
  if (node.parent >= 0) {
    X_WN = X_WN_initial_[node.parent] * node.X_PN;
    nodes_[node.parent].children.push_back(index);
    if (!node.body) owner = body_owner_[node.parent];
  }
  index_.emplace(node.name, index);
  nodes_.push_back(std::move(node));
  X_WN_initial_.push_back(X_WN);
  body_owner_.push_back(owner);
  return index;
}

}  // namespace kitchensim::sim
