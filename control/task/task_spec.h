#pragma once

#include <Eigen/Core>
#include <string>

namespace kitchensim::control {

/// The a-priori knowledge of one pick-and-place episode (model): where to look, where to put the
/// object, the geometry of the object and of the grasp. Positions are in the world frame W [m].
/// A scenario's `task:` block fills it (cli/task_config.h); a sweep may vary it per episode.
struct TaskSpec {
  std::string object;                       ///< catalogue name of the object's look (perception)
  Eigen::Vector3d p_W_search{0.6, 0, 0.9};  ///< where the object is expected (A's region)
  /// B: the point on its support to put the object on (z the support's top: the surface, or a
  /// fixture standing on it)
  Eigen::Vector3d p_W_place{0.6, -0.25, 0.9};
  /// the object stands this tall on its support (a scenario takes it from the object's shape)
  double object_height_m = 0.122;
  double object_width_m = 0.066;  ///< its width between the pads (a touch search's check)
  double surface_z_m = 0.9;  ///< height of the support surface at A (and B unless it has its own)
  /// tcp above the surface while grasping: 3.5 cm below the object's top (half way up an object
  /// shorter than 7 cm), where the pads hold it and the palm stays clear of its rim
  double grasp_height_m = 0.087;
  double carry_height_m = 0.2;  ///< tcp above the surface while transporting
  /// Optional switches must beat staying by this margin in E*a (decision::DecisionOptions::
  /// hysteresis); 0, the paper's pure-utility switching, by default.
  double switch_hysteresis = 0.0;
  /// Another object like the task's that fell within reach (T2) is picked after this one and
  /// put this far from the previous object's place [m].
  Eigen::Vector2d place_step_W{0.0, -0.1};
};

}  // namespace kitchensim::control
