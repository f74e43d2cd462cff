#include "sim/sensors/camera_calibration_error.h"

#include <numbers>
#include <string>

#include "common/random.h"

namespace kitchensim::sim {
namespace {

// A rotation whose rotation vector has independent N(0, sigma^2) components, from its own
// stream (so that one accuracy's draws do not depend on the other's).
Eigen::Isometry3d RandomRotation(double sigma_deg, std::uint64_t seed) {
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  if (sigma_deg <= 0.0) return R;
  RandomStream draw(seed);
  const double sigma_rad = sigma_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d v(draw.Normal(0.0, sigma_rad), draw.Normal(0.0, sigma_rad),
                          draw.Normal(0.0, sigma_rad));
  if (v.norm() > 0.0) R.linear() = Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
  return R;
}

}  // namespace

Eigen::Isometry3d DrawCalibrationError(const Scene& scene, int mount,
                                       const CalibrationAccuracy& accuracy,
                                       std::uint64_t episode_seed) {
  const SceneNode& node = scene.nodes().at(mount);
  const bool on_link = node.parent >= 0;
  const std::string& link = on_link ? scene.nodes()[node.parent].name : node.name;
  // exactly the identity for an exact calibration (the images then are bit for bit as without)
  Eigen::Isometry3d X_CA = Eigen::Isometry3d::Identity();
  if (accuracy.rig_deg > 0.0) {
    const Eigen::Isometry3d X_PC = on_link ? node.X_PN : Eigen::Isometry3d::Identity();
    X_CA = X_PC.inverse() *
           RandomRotation(accuracy.rig_deg,
                          DeriveSeed(episode_seed, "calibration_error/rig/" + link)) *
           X_PC;
  }
  if (accuracy.camera_deg > 0.0) {
    X_CA = X_CA * RandomRotation(accuracy.camera_deg,
                                 DeriveSeed(episode_seed, "calibration_error/camera/" + node.name));
  }
  return X_CA;
}

}  // namespace kitchensim::sim
