#include "control/task/touch_probe.h"

#include <algorithm>
#include <cmath>

namespace kitchensim::control {

TouchProbe::TouchProbe(const TouchProbeOptions& options, const Eigen::Vector3d& p_W_grasp)
    : options_(options), p_W_grasp_(p_W_grasp) {
  FillGrid();
  NextPoint();
}

void TouchProbe::FillGrid() {
  const int half = std::max(0, options_.grid_size / 2);
  std::vector<Point> grid;
  for (int i = -half; i <= half; ++i) {
    for (int j = -half; j <= half; ++j) {
      const Eigen::Vector2d d(2.0 * options_.grid_step_m * i, options_.grid_step_m * j);
      grid.push_back({p_W_grasp_.head<2>() + d, false});
    }
  }
  // nearest first; equal distances in grid order, so the sequence is deterministic
  const Eigen::Vector2d c = p_W_grasp_.head<2>();
  std::stable_sort(grid.begin(), grid.end(), [&](const Point& a, const Point& b) {
    return (a.xy - c).norm() < (b.xy - c).norm() - 1e-12;
  });
  queue_.assign(grid.begin(), grid.end());
}

void TouchProbe::NextPoint() {
  if (queue_.empty()) {
    exhausted_ = true;
    FillGrid();
  }
  point_ = queue_.front();
  queue_.pop_front();
  phase_ = Phase::kAbove;
}

TouchProbeOutput TouchProbe::Step(const TouchProbeInput& in) {
  TouchProbeOutput out;
  const double z_grasp = p_W_grasp_.z();
  const double z_above = z_grasp + options_.descent_m;
  const Eigen::Vector3d above(point_.xy.x(), point_.xy.y(), z_above);
  const Eigen::Vector3d at(point_.xy.x(), point_.xy.y(), z_grasp);
  const bool open = in.gripper == GripperState::kOpen;
  // above a point the hand is open (a command only when it is not opening already)
  auto keep_open = [&] {
    if (!open && in.gripper != GripperState::kOpening)
      out.gripper = TouchProbeOutput::Gripper::kOpen;
  };
  switch (phase_) {
    case Phase::kAbove:
      out.p_WD = above;
      keep_open();
      if (open && (in.p_WE - above).norm() < 0.01) {
        phase_ = Phase::kDescend;
        f_baseline_N_ = in.f_z_N;
      }
      break;
    case Phase::kDescend:
      // a quarter second ahead at the approach speed: the arm's carrot moves no faster
      out.p_WD = Eigen::Vector3d(
          at.x(), at.y(), std::max(z_grasp, in.p_WE.z() - options_.approach_speed_mps * 0.25));
      if (in.f_z_N - f_baseline_N_ > options_.contact_force_N) {
        // a finger landed on something (the object's top, a neighbour): not here
        phase_ = Phase::kRise;
        ++probes_;
      } else if (in.p_WE.z() < z_grasp + 0.004) {
        phase_ = Phase::kClose;
        out.gripper = TouchProbeOutput::Gripper::kClose;
        ++probes_;
      }
      break;
    case Phase::kClose:
      out.p_WD = at;
      if (found_) break;
      if (in.gripper == GripperState::kHolding) {
        const double w = in.contact_width_m;
        if (std::abs(w - options_.object_width_m) <= options_.width_tolerance_m) {
          found_ = true;
          p_W_found_ = in.p_WE;
          break;
        }
        if (!point_.refinement && w < options_.object_width_m) {
          const double r = 0.5 * options_.object_width_m;
          const double dx =
              options_.pad_half_width_m + std::sqrt(std::max(0.0, r * r - 0.25 * w * w));
          queue_.push_front({point_.xy - Eigen::Vector2d(dx, 0), true});
          queue_.push_front({point_.xy + Eigen::Vector2d(dx, 0), true});
        }
        phase_ = Phase::kRise;
      } else if (in.gripper == GripperState::kClosedEmpty || in.gripper == GripperState::kLost) {
        phase_ = Phase::kRise;
      }
      break;
    case Phase::kRise:
      out.p_WD = above;
      keep_open();
      if (open && (in.p_WE - above).norm() < 0.01) NextPoint();
      break;
  }
  return out;
}

}  // namespace kitchensim::control
