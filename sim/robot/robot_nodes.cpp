#include "sim/robot/robot_nodes.h"

#include <map>

#include "common/input_error.h"

namespace kitchensim::sim {
namespace {

bool IsIdentity(const Eigen::Isometry3d& X) { return X.matrix().isIdentity(1e-12); }

Look LookOf(const VisualDescription& visual) {
  Look look;
  if (visual.rgba) look.rgb = visual.rgba->head<3>().cwiseMax(0.0).cwiseMin(1.0);
  return look;
}

Shape VisualShape(const RobotDescription& robot, const LinkDescription& link,
                  const VisualDescription& visual, MeshCache& meshes) {
  try {
    return ShapeFromUrdfGeometry(visual.geometry, meshes);
  } catch (const InputError& e) {
    throw InputError(robot.file.string(), link.line, "link[" + link.name + "].visual",
                     e.message() + " (" + e.file() + ")");
  }
}

}  // namespace

Shape ShapeFromUrdfGeometry(const GeometryDescription& g, MeshCache& meshes) {
  Shape shape;
  switch (g.shape) {
    case GeometryDescription::Shape::kBox:
      shape.kind = Shape::Kind::kBox;
      shape.size = g.size;
      break;
    case GeometryDescription::Shape::kSphere:
      shape.kind = Shape::Kind::kSphere;
      shape.radius = g.size.x();
      break;
    case GeometryDescription::Shape::kCylinder:
      shape.kind = Shape::Kind::kCylinder;
      shape.radius = g.size.x();
      shape.length = g.size.y();
      break;
    case GeometryDescription::Shape::kMesh: {
      shape.kind = Shape::Kind::kMesh;
      MeshImportOptions options;
      options.scale = g.size;
      // URDF meshes follow the file's own convention only where the format fixes one (DAE,
      // glTF); OBJ and STL are taken as z-up metres, as ROS tools do
      shape.mesh = meshes.Get(g.mesh_file, options);
      shape.mesh_file = g.mesh_file.string();
      break;
    }
  }
  return shape;
}

void AddRobotNodes(Scene& scene, int robot_index, const RobotDescription& robot,
                   const std::string& prefix, MeshCache& meshes) {
  const RobotPlacement& placement = scene.robots().at(robot_index);
  std::map<std::string, int> node_of_link;
  std::map<std::string, const JointDescription*> parent_joint;
  for (const auto& j : robot.joints) parent_joint[j.child_link] = &j;

  // links in an order where parents come first: walk down from the root
  std::vector<const LinkDescription*> order;
  std::map<std::string, const LinkDescription*> by_name;
  for (const auto& l : robot.links) by_name[l.name] = &l;
  std::vector<std::string> stack = {robot.root_link};
  while (!stack.empty()) {
    const std::string name = stack.back();
    stack.pop_back();
    order.push_back(by_name.at(name));
    // children in reverse document order so that they come out in document order
    for (auto it = robot.joints.rbegin(); it != robot.joints.rend(); ++it) {
      if (it->parent_link == name) stack.push_back(it->child_link);
    }
  }

  for (const LinkDescription* link : order) {
    SceneNode node;
    node.name = prefix + link->name;
    if (scene.Find(node.name)) {
      throw InputError(placement.file, placement.line, "robots." + placement.name,
                       "link '" + link->name + "' has the name of an existing node '" + node.name +
                           "'; give the robot a prefix");
    }
    node.robot = robot_index;
    node.file = robot.file.string();
    node.line = link->line;
    auto pj = parent_joint.find(link->name);
    if (pj == parent_joint.end()) {
      node.X_PN = placement.X_WB;  // the root sits where the scene places the robot
    } else {
      node.parent = node_of_link.at(pj->second->parent_link);
      node.X_PN = pj->second->X_PJ;  // zero joint position
    }
    // the first visual rides on the link node itself when it sits at the link frame
    const bool first_inline = !link->visuals.empty() && IsIdentity(link->visuals[0].geometry.X_LG);
    if (first_inline) {
      node.shape = VisualShape(robot, *link, link->visuals[0], meshes);
      node.look = LookOf(link->visuals[0]);
    }
    const int index = scene.AddNode(std::move(node));
    node_of_link[link->name] = index;
    for (std::size_t v = 0; v < link->visuals.size(); ++v) {
      const auto& visual = link->visuals[v];
      if (v == 0 && first_inline) continue;
      SceneNode child;
      child.name = prefix + link->name + "/visual" + std::to_string(v);
      child.parent = index;
      child.robot = robot_index;
      child.X_PN = visual.geometry.X_LG;
      child.shape = VisualShape(robot, *link, visual, meshes);
      child.look = LookOf(visual);
      child.file = robot.file.string();
      child.line = link->line;
      scene.AddNode(std::move(child));
    }
  }
}

}  // namespace kitchensim::sim
