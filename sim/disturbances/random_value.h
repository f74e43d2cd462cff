#pragma once

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <string>
#include <string_view>

#include "common/random.h"
#include "common/yaml_node.h"

namespace kitchensim::sim {

/// A number in a scenario that is either fixed or drawn once per episode:
///   2.5                       fixed
///   {uniform: [lo, hi]}       uniform in [lo, hi)
///   {normal: [mean, stddev]}  normal
/// Every such number has a valid range (a time is >= 0, a probability in [0, 1]). A fixed value
/// and a uniform's [lo, hi] must lie inside it; a normal's mean +- 6 standard deviations too
/// (a draw outside then has a probability of 2e-9). A drawn value is checked like a fixed one.
struct RandomScalar {
  enum class Kind { kFixed, kUniform, kNormal };
  Kind kind = Kind::kFixed;
  double a = 0.0;  ///< fixed value, lower bound, or mean
  double b = 0.0;  ///< upper bound or standard deviation
  /// The valid range and where the number was written, for the error of a draw outside it.
  double valid_lo = -std::numeric_limits<double>::infinity();
  double valid_hi = std::numeric_limits<double>::infinity();
  std::string unit;
  std::string file;
  int line = 0;
  std::string key;

  static RandomScalar Fixed(double v) {
    RandomScalar r;
    r.a = r.b = v;
    return r;
  }
  /// The fixed value or a draw. @throws InputError at the number's file, line and key when a
  /// draw falls outside the valid range.
  double Sample(RandomStream& random) const;
  bool is_random() const { return kind != Kind::kFixed; }
  /// Multiplies values, bounds and range by `factor` > 0 (degrees to radians).
  void Scale(double factor);
};

/// Reads one of the forms above whose values must lie in [lo, hi] (`unit` for messages).
/// @throws InputError on anything else, lo > hi, a negative stddev, or values outside the range.
RandomScalar ReadRandomScalar(const YamlNode& node, double lo, double hi, std::string_view unit);

/// A pose whose xyz and rpy components are RandomScalars (rpy in radians, or rpy_deg).
struct RandomPose {
  std::array<RandomScalar, 3> xyz{};
  std::array<RandomScalar, 3> rpy{};  ///< radians
  Eigen::Isometry3d Sample(RandomStream& random) const;
};

/// Reads {xyz: [...], rpy: [...] | rpy_deg: [...]} with RandomScalar components: positions
/// within kMaxPositionM (sim/scene/pose_yaml.h), angles within +-1000 rad (+-1e5 deg).
RandomPose ReadRandomPose(const YamlNode& node);
/// Reads a list of three RandomScalars, each in [lo, hi].
std::array<RandomScalar, 3> ReadRandomVector3(const YamlNode& node, double lo, double hi,
                                              std::string_view unit);
Eigen::Vector3d SampleVector3(const std::array<RandomScalar, 3>& v, RandomStream& random);

}  // namespace kitchensim::sim
