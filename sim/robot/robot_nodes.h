#pragma once

#include <memory>

#include "common/robot_description.h"
#include "sim/scene/mesh_loader.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// Adds one scene node per URDF link of a placed robot, named `prefix + link name`, so that
/// sensors and mounts follow the links. A link's first visual becomes the node's shape and look;
/// further visuals become child nodes `<link>/visual<k>`. The nodes carry `robot = robot_index`:
/// the physics world leaves them to the robot's multibody.
/// @throws InputError (the URDF's file and line) when a visual mesh cannot be read.
void AddRobotNodes(Scene& scene, int robot_index, const RobotDescription& robot,
                   const std::string& prefix, MeshCache& meshes);

/// A scene shape for a URDF geometry (meshes through the same assimp path as scene meshes).
Shape ShapeFromUrdfGeometry(const GeometryDescription& geometry, MeshCache& meshes);

}  // namespace kitchensim::sim
