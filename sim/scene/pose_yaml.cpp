#include "sim/scene/pose_yaml.h"

#include <cmath>

#include "common/message_text.h"

namespace kitchensim::sim {

Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d ReadPosition(const YamlNode& node) {
  const Eigen::Vector3d p = node.AsVector3();
  if (p.cwiseAbs().maxCoeff() > kMaxPositionM) {
    node.Fail("expected coordinates in " + FormatRange(-kMaxPositionM, kMaxPositionM, "m") +
              ", found [" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ", " +
              FormatNumber(p.z()) + "]");
  }
  return p;
}

namespace {

Eigen::Vector3d ReadAngles(const YamlNode& node, double max, const char* unit) {
  const Eigen::Vector3d a = node.AsVector3();
  if (a.cwiseAbs().maxCoeff() > max) {
    node.Fail("expected angles in " + FormatRange(-max, max, unit) + ", found [" +
              FormatNumber(a.x()) + ", " + FormatNumber(a.y()) + ", " + FormatNumber(a.z()) + "]");
  }
  return a;
}

}  // namespace

Eigen::Isometry3d ReadPose(const YamlNode& node) {
  if (!node.IsMap()) node.Fail("expected a pose map with xyz and rpy, rpy_deg or quat");
  node.ExpectKeys({"xyz", "rpy", "rpy_deg", "quat"});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (auto xyz = node.Find("xyz")) X.translation() = ReadPosition(*xyz);
  const int n_rotations = node.Has("rpy") + node.Has("rpy_deg") + node.Has("quat");
  if (n_rotations > 1) node.Fail("give at most one of rpy, rpy_deg and quat");
  if (auto rpy = node.Find("rpy")) X.linear() = RotationFromRpy(ReadAngles(*rpy, 1e3, "rad"));
  if (auto rpy = node.Find("rpy_deg")) {
    X.linear() = RotationFromRpy(ReadAngles(*rpy, 1e5, "deg") * M_PI / 180.0);
  }
  if (auto quat = node.Find("quat")) {
    const std::vector<double> q = quat->AsDoubles(4);
    Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
    if (quaternion.norm() < 1e-6 || quaternion.norm() > 1e6) {
      quat->Fail("expected a unit quaternion [w, x, y, z], found one of norm " +
                 FormatNumber(quaternion.norm()));
    }
    X.linear() = quaternion.normalized().toRotationMatrix();
  }
  return X;
}

}  // namespace kitchensim::sim
