#pragma once

#include <Eigen/Geometry>
#include <array>

#include "common/random.h"
#include "common/yaml_node.h"

namespace kitchensim::sim {

/// A number in a scenario that is either fixed or drawn once per episode:
///   2.5                       fixed
///   {uniform: [lo, hi]}       uniform in [lo, hi)
///   {normal: [mean, stddev]}  normal
struct RandomScalar {
  enum class Kind { kFixed, kUniform, kNormal };
  Kind kind = Kind::kFixed;
  double a = 0.0;  ///< fixed value, lower bound, or mean
  double b = 0.0;  ///< upper bound or standard deviation

  static RandomScalar Fixed(double v) { return {Kind::kFixed, v, v}; }
  double Sample(RandomStream& random) const;
  bool is_random() const { return kind != Kind::kFixed; }
};

/// @throws InputError on anything but the forms above, or lo > hi, or stddev < 0.
RandomScalar ReadRandomScalar(const YamlNode& node);

/// A pose whose xyz and rpy components are RandomScalars (rpy in radians, or rpy_deg).
struct RandomPose {
  std::array<RandomScalar, 3> xyz{};
  std::array<RandomScalar, 3> rpy{};  ///< radians
  Eigen::Isometry3d Sample(RandomStream& random) const;
};

/// Reads {xyz: [...], rpy: [...] | rpy_deg: [...]} with RandomScalar components.
RandomPose ReadRandomPose(const YamlNode& node);
/// Reads a list of three RandomScalars.
std::array<RandomScalar, 3> ReadRandomVector3(const YamlNode& node);
Eigen::Vector3d SampleVector3(const std::array<RandomScalar, 3>& v, RandomStream& random);

}  // namespace kitchensim::sim
