#pragma once

#include <Eigen/Core>
#include <deque>

#include "control/arm/gripper_logic.h"

namespace kitchensim::control {

/// Settings of a touch search (assets/skills/localise_touch.yaml). Lengths in m, world frame.
struct TouchProbeOptions {
  /// Grid spacing along the closing axis (world y). Across it (world x) the fingers meet the
  /// object over its whole diameter, so that axis takes twice the step.
  double grid_step_m = 0.012;
  int grid_size = 5;       ///< grid points per side (odd: the expected point is one)
  double descent_m = 0.1;  ///< the guarded descent ends at the grasp height, starts this high
  double approach_speed_mps = 0.05;
  double contact_force_N = 3.0;   ///< an upward force change this large: the fingers landed
  double object_width_m = 0.066;  ///< the object's width between the pads
  /// Half the pads' extent across the closing axis: flat pads meet an upright cylinder at its
  /// full width wherever its axis is within this of the tcp, so this is the probe's accuracy
  /// across the fingers (along them it is the fingers' own centring, about 1 mm).
  double pad_half_width_m = 0.009;
  /// Fingers stopped within this of the width: the object is between them, its axis within
  /// sqrt(r^2 - (r - tol/2)^2) of the tcp (1 cm for a can and 3 mm).
  double width_tolerance_m = 0.003;
};

/// What the probe needs each tick.
struct TouchProbeInput {
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();  ///< tcp [m, world]
  double f_z_N = 0.0;                              ///< wrist force along world z [N]
  GripperState gripper = GripperState::kIdle;
  double contact_width_m = 0.0;  ///< GripperLogic::contact_width() while holding
};

/// What the probe wants: the tcp's next set-point and a gripper command when one is due.
struct TouchProbeOutput {
  enum class Gripper { kNone, kOpen, kClose };
  Eigen::Vector3d p_WD = Eigen::Vector3d::Zero();  ///< tcp set-point [m, world]
  Gripper gripper = Gripper::kNone;
};

/// Localisation by touch with a parallel-jaw gripper, pointing down: over each point of a grid
/// around the expected position (nearest first) the open hand descends to the grasp height and
/// closes. Fingers that stop within the tolerance of the object's width have it between the
/// pads, and the object is where the tcp is. Fingers that stop short met it with the pads'
/// edges: a chord w of a cylinder of radius r lies sqrt(r^2 - (w/2)^2) from its axis, so the axis
/// is that plus the pads' half width from the tcp, and the hand tries both sides next. Fingers that
/// close on nothing, or land on something on the way down (felt at the wrist), move on to the next
/// point. Pure logic on given readings: no physics. Per-skill-run state.
class TouchProbe {
 public:
  /// @param p_W_grasp the tcp at the grasp height over the expected point [m, world].
  TouchProbe(const TouchProbeOptions& options, const Eigen::Vector3d& p_W_grasp);

  TouchProbeOutput Step(const TouchProbeInput& in);

  bool found() const { return found_; }
  /// The tcp when the pads closed on the object (valid when found()) [m, world].
  const Eigen::Vector3d& p_W_found() const { return p_W_found_; }
  /// Every grid point was tried once (the probe then starts over).
  bool exhausted() const { return exhausted_; }
  int probes() const { return probes_; }  ///< descents made

 private:
  enum class Phase { kAbove, kDescend, kClose, kRise };
  struct Point {
    Eigen::Vector2d xy;
    bool refinement = false;  // an off-axis retry: not refined again
  };
  void FillGrid();
  void NextPoint();

  TouchProbeOptions options_;
  Eigen::Vector3d p_W_grasp_;
  std::deque<Point> queue_;
  Point point_;
  Phase phase_ = Phase::kAbove;
  double f_baseline_N_ = 0.0;
  bool found_ = false, exhausted_ = false;
  Eigen::Vector3d p_W_found_ = Eigen::Vector3d::Zero();
  int probes_ = 0;
};

}  // namespace kitchensim::control
