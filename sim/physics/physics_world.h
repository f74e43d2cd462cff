#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "sim/physics/impact_event.h"
#include "sim/physics/physics_config.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

class BulletWorld;  // sim/physics/bullet_world.h: the Bullet objects, for sim/ code only

/// The Bullet world built from a scene graph: one episode's physical state.
///
/// Every node with a body becomes a rigid body (static, dynamic or kinematic) whose collision
/// shape is its own shape plus the shapes of attached descendants; static geometry without a
/// body becomes static collision objects. The world steps at a fixed rate; after every step the
/// world pose of every scene node follows the physics and new impacts are collected.
class PhysicsWorld {
 public:
  /// @param scene must outlive the world.
  PhysicsWorld(const Scene& scene, const PhysicsConfig& config);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Advances by one fixed step of 1/rate_hz.
  void Step();

  double time() const { return time_s_; }
  double dt() const { return 1.0 / config_.rate_hz; }
  long step_count() const { return steps_; }
  /// The solver iterations of the last step: PhysicsConfig::solver_iterations while a robot link
  /// touches a dynamic body (a grasp, a push), free_solver_iterations otherwise.
  int solver_iterations_last_step() const { return iterations_last_step_; }
  const Scene& scene() const { return scene_; }
  const PhysicsConfig& config() const { return config_; }

  /// World pose of every scene node after the last step (X_WN[i] for node i).
  const std::vector<Eigen::Isometry3d>& world_poses() const { return X_WN_; }
  const Eigen::Isometry3d& world_pose(int node) const { return X_WN_.at(node); }
  /// Linear velocity of a body node's origin in the world [m/s]; zero for static geometry.
  Eigen::Vector3d LinearVelocity(int node) const;
  Eigen::Vector3d AngularVelocity(int node) const;

  /// Impacts since the last call, in time order.
  std::vector<ImpactEvent> TakeImpacts();

  /// Places a dynamic body at a pose with a velocity, waking it (a drop or a throw).
  /// @pre node has a dynamic body.
  void SetBodyState(int node, const Eigen::Isometry3d& X_WN, const Eigen::Vector3d& v_W,
                    const Eigen::Vector3d& w_W);
  /// Moves a kinematic body to `X_WN` by the end of the next step; contacts see the implied
  /// velocity. @pre node has a kinematic body.
  void SetKinematicTarget(int node, const Eigen::Isometry3d& X_WN);
  /// Takes a body out of the world (it neither collides nor moves) or puts it back.
  void SetBodyEnabled(int node, bool enabled);
  bool IsBodyEnabled(int node) const;
  /// True while Bullet's deactivation has a dynamic body asleep: it rested (below Bullet's
  /// sleeping thresholds, 0.8 m/s and 1 rad/s) for 2 s and is neither integrated nor solved
  /// until a contact, SetBodyState or SetBodyEnabled wakes it.
  bool IsBodySleeping(int node) const;

  /// The Bullet objects, for sim/ code (robots, sensors) only.
  BulletWorld& bullet() { return *bullet_; }
  const BulletWorld& bullet() const { return *bullet_; }

  /// Recomputes node world poses after bodies were changed from outside (sim/robot). A node
  /// moved so (a reset, a teleport) has not moved through space: it had no velocity.
  void SyncWorldPoses();

 private:
  // Whether a robot link and a dynamic body were in contact at the last step (a grasp, a push):
  // such a step gets config_.solver_iterations, any other free_solver_iterations.
  bool RobotTouchesADynamicBody() const;
  void UpdateWorldPoses();
  void DetectImpacts();
  void StopCompoundBodiesAtSurfacesPassed();

  const Scene& scene_;
  PhysicsConfig config_;
  std::unique_ptr<BulletWorld> bullet_;
  std::vector<Eigen::Isometry3d> X_WN_;
  // node poses at the start of this step and of the one before: the velocity of robot links
  // (which Bullet keeps as joint rates) before the step, for the approach speed of impacts
  std::vector<Eigen::Isometry3d> X_WN_step_start_;
  std::vector<Eigen::Isometry3d> X_WN_last_step_start_;
  std::vector<ImpactEvent> impacts_;
  double time_s_ = 0.0;
  long steps_ = 0;
  int iterations_last_step_ = 0;
};

}  // namespace kitchensim::sim
