#include "sim/scene/pose_yaml.h"

#include <cmath>

namespace kitchensim::sim {

Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d ReadPose(const YamlNode& node) {
  if (!node.IsMap()) node.Fail("expected a pose map with xyz and rpy, rpy_deg or quat");
  node.ExpectKeys({"xyz", "rpy", "rpy_deg", "quat"});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (auto xyz = node.Find("xyz")) X.translation() = xyz->AsVector3();
  const int n_rotations = node.Has("rpy") + node.Has("rpy_deg") + node.Has("quat");
  if (n_rotations > 1) node.Fail("give at most one of rpy, rpy_deg and quat");
  if (auto rpy = node.Find("rpy")) X.linear() = RotationFromRpy(rpy->AsVector3());
  if (auto rpy = node.Find("rpy_deg")) {
    X.linear() = RotationFromRpy(rpy->AsVector3() * M_PI / 180.0);
  }
  if (auto quat = node.Find("quat")) {
    const std::vector<double> q = quat->AsDoubles(4);
    Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
    if (quaternion.norm() < 1e-6) quat->Fail("expected a unit quaternion [w, x, y, z], found zero");
    X.linear() = quaternion.normalized().toRotationMatrix();
  }
  return X;
}

}  // namespace kitchensim::sim
