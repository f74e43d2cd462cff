#pragma once

#include <Eigen/Geometry>

namespace kitchensim::control {

/// Where the held object sits in the hand: its position in the tcp frame E. Two sources know
/// it. The grasp closed on the target estimate, so vision's error stays in the hand as an offset
/// (the pads centre the object across them, not along them). The pads' tactile arrays feel
/// where the object presses, in the hand's own frame and without the cameras' calibration
/// error. Each axis fuses the two by their variances; without either source the object is
/// believed at the tcp, as a gripper without tactile arrays must assume.
class HeldObjectEstimate {
 public:
  /// The hold is over (an open or empty hand): nothing is known any more.
  void Reset();
  /// The grasp holds: the target estimate it closed on, with its 1-sigma error (NaN or
  /// non-finite: no vision prior, as after a touch search).
  void Begin(const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& p_W_target, double sigma_m);
  /// One reading of the pads' centre of pressure while holding, with its 1-sigma error per
  /// axis. The readings are averaged: their noise shrinks, their interpolation error between
  /// taxels does not, so the mean keeps the single reading's error in the fusion.
  void AddPressure(const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& p_W, double accuracy_m);

  bool holding() const { return holding_; }
  /// The object's position in E's x-y plane (z is 0: a put-down finds the support by force);
  /// zero while nothing is known.
  Eigen::Vector3d p_E() const;
  /// Where the tcp must be for the object to be at p_W_object with the hand at R_WE (a
  /// horizontal shift).
  Eigen::Vector3d TcpFor(const Eigen::Vector3d& p_W_object, const Eigen::Matrix3d& R_WE) const;

 private:
  bool holding_ = false;
  bool vision_ = false;
  Eigen::Vector3d p_E_vision_ = Eigen::Vector3d::Zero();
  double vision_var_ = 0.0;
  int pressure_count_ = 0;
  Eigen::Vector3d p_E_pressure_sum_ = Eigen::Vector3d::Zero();
  double pressure_var_ = 0.0;
};

}  // namespace kitchensim::control
