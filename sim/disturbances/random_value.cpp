#include "sim/disturbances/random_value.h"

#include <cmath>

#include "sim/scene/pose_yaml.h"

namespace kitchensim::sim {

double RandomScalar::Sample(RandomStream& random) const {
  switch (kind) {
    case Kind::kFixed:
      return a;
    case Kind::kUniform:
      return random.Uniform(a, b);
    case Kind::kNormal:
      return random.Normal(a, b);
  }
  return a;
}

RandomScalar ReadRandomScalar(const YamlNode& node) {
  if (node.IsScalar()) return RandomScalar::Fixed(node.AsDouble());
  if (!node.IsMap()) node.Fail("expected a number, {uniform: [lo, hi]} or {normal: [mean, sd]}");
  node.ExpectKeys({"uniform", "normal"});
  if (node.size() != 1) node.Fail("expected exactly one of uniform and normal");
  if (auto u = node.Find("uniform")) {
    const auto v = u->AsDoubles(2);
    if (v[0] > v[1]) u->Fail("expected lo <= hi in [lo, hi]");
    return {RandomScalar::Kind::kUniform, v[0], v[1]};
  }
  const YamlNode n = node.Get("normal");
  const auto v = n.AsDoubles(2);
  if (v[1] < 0) n.Fail("expected a non-negative standard deviation");
  return {RandomScalar::Kind::kNormal, v[0], v[1]};
}

std::array<RandomScalar, 3> ReadRandomVector3(const YamlNode& node) {
  const auto e = node.Elements();
  if (e.size() != 3) node.Fail("expected a list of 3 values");
  return {ReadRandomScalar(e[0]), ReadRandomScalar(e[1]), ReadRandomScalar(e[2])};
}

RandomPose ReadRandomPose(const YamlNode& node) {
  if (!node.IsMap()) node.Fail("expected a pose map with xyz and rpy or rpy_deg");
  node.ExpectKeys({"xyz", "rpy", "rpy_deg"});
  if (node.Has("rpy") && node.Has("rpy_deg")) node.Fail("give at most one of rpy and rpy_deg");
  RandomPose pose;
  for (auto& r : pose.rpy) r = RandomScalar::Fixed(0.0);
  for (auto& x : pose.xyz) x = RandomScalar::Fixed(0.0);
  if (auto xyz = node.Find("xyz")) pose.xyz = ReadRandomVector3(*xyz);
  if (auto rpy = node.Find("rpy")) pose.rpy = ReadRandomVector3(*rpy);
  if (auto rpy = node.Find("rpy_deg")) {
    pose.rpy = ReadRandomVector3(*rpy);
    for (auto& r : pose.rpy) {
      r.a *= M_PI / 180.0;
      r.b *= M_PI / 180.0;
    }
  }
  return pose;
}

Eigen::Vector3d SampleVector3(const std::array<RandomScalar, 3>& v, RandomStream& random) {
  const double x = v[0].Sample(random);
  const double y = v[1].Sample(random);
  const double z = v[2].Sample(random);
  return Eigen::Vector3d(x, y, z);
}

Eigen::Isometry3d RandomPose::Sample(RandomStream& random) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = SampleVector3(xyz, random);
  X.linear() = RotationFromRpy(SampleVector3(rpy, random));
  return X;
}

}  // namespace kitchensim::sim
