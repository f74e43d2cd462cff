#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/robot_description.h"
#include "sim/scene/acoustic_material.h"
#include "sim/scene/robot_sensors.h"
#include "sim/scene/shape.h"

namespace kitchensim::sim {

/// How a node takes part in the physics.
struct BodySpec {
  enum class Type { kStatic, kDynamic, kKinematic };
  Type type = Type::kStatic;
  double mass_kg = 0.0;  ///< dynamic bodies only, > 0
  /// Principal moments about the centre of mass in the node's axes [kg m^2]; computed from the
  /// shape (uniform density) when not given.
  std::optional<Eigen::Vector3d> inertia_kgm2;
  double friction = 0.6;           ///< Coulomb coefficient (Bullet combines by product)
  double rolling_friction = 0.0;   ///< [m], resists rolling
  double spinning_friction = 0.0;  ///< [m], resists spinning about the contact normal
  double restitution = 0.2;        ///< coefficient of restitution (Bullet combines by product)
  double linear_damping = 0.0;     ///< [1/s]
  double angular_damping = 0.0;    ///< [1/s]
};

/// What a node looks like to the cameras.
struct Look {
  Eigen::Vector3d rgb = Eigen::Vector3d(0.7, 0.7, 0.7);  ///< linear albedo in [0, 1]
  std::filesystem::path texture;                         ///< optional image, resolved path
};

/// A light source attached to a node; it shines from the node's origin.
struct LightSpec {
  enum class Type { kPoint, kDirectional };
  Type type = Type::kPoint;
  double intensity = 1.0;  ///< relative radiant intensity; the renderer's exposure maps it
  Eigen::Vector3d rgb = Eigen::Vector3d::Ones();
  /// Directional lights shine along the node's -z axis.
};

/// One node of the scene graph. Its pose is relative to its parent.
struct SceneNode {
  std::string name;
  int parent = -1;  ///< index into Scene::nodes(), -1 for a root
  std::vector<int> children;
  Eigen::Isometry3d X_PN = Eigen::Isometry3d::Identity();
  std::optional<Shape> shape;
  std::optional<BodySpec> body;
  Look look;
  AcousticMaterial acoustic = AcousticMaterial::kNone;
  std::vector<std::string> tags;  ///< graspable, occluder, surface, wall, ...
  std::optional<LightSpec> light;
  std::string file;  ///< the scene file and line that defined the node, for messages
  int line = 0;
  /// For robot links: the index of the robot in Scene::robots(), whose multibody moves the
  /// node; -1 for ordinary nodes.
  int robot = -1;

  bool HasTag(const std::string& tag) const;
};

/// A robot placed in the scene: its URDF, read and checked at load time, and where it stands.
/// Its links are scene nodes named `prefix + link name` (see sim/robot/robot_nodes.h).
struct RobotPlacement {
  std::string name;
  std::filesystem::path urdf;  ///< resolved against the scene file's folder
  std::string prefix;          ///< node-name prefix of its links, empty by default
  std::shared_ptr<const RobotDescription> description;
  RobotSensors sensors;  ///< its sensors file, or none
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::string file;
  int line = 0;
};

/// The scene graph: immutable after loading, shared read-only by every episode.
///
/// Rigid bodies: a node with a `body` is one rigid body; its collision shape is its own shape
/// together with the shapes of descendants that have no body of their own (rigidly attached).
/// A node with a shape and no body anywhere above it is static geometry.
class Scene {
 public:
  Scene() = default;

  const std::string& name() const { return name_; }
  const std::vector<SceneNode>& nodes() const { return nodes_; }
  const SceneNode& node(int index) const { return nodes_.at(static_cast<std::size_t>(index)); }
  /// The index of a node by name.
  std::optional<int> Find(const std::string& name) const;
  /// Node poses in the world as loaded (time 0), one per node.
  const std::vector<Eigen::Isometry3d>& initial_world_poses() const { return X_WN_initial_; }
  /// The node whose rigid body carries this node (itself, an ancestor with a body), or -1 for
  /// static geometry without a body anywhere above it.
  int BodyOwner(int index) const { return body_owner_.at(static_cast<std::size_t>(index)); }
  const Eigen::Vector3d& gravity() const { return gravity_; }
  const std::vector<RobotPlacement>& robots() const { return robots_; }
  const std::filesystem::path& file() const { return file_; }

  /// Adds a node (used by the loader and by sim/robot for link nodes). The parent must exist.
  /// @returns the new node's index.
  int AddNode(SceneNode node);
  void set_name(std::string name) { name_ = std::move(name); }
  void set_gravity(const Eigen::Vector3d& g) { gravity_ = g; }
  void set_file(std::filesystem::path file) { file_ = std::move(file); }
  void AddRobot(RobotPlacement robot) { robots_.push_back(std::move(robot)); }

 private:
  std::string name_;
  std::filesystem::path file_;
  std::vector<SceneNode> nodes_;  ///< parents always before their children
  std::map<std::string, int> index_;
  std::vector<Eigen::Isometry3d> X_WN_initial_;
  std::vector<int> body_owner_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d(0, 0, -9.81);
  std::vector<RobotPlacement> robots_;
};

}  // namespace kitchensim::sim
