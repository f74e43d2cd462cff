#include "sim/disturbances/random_value.h"

#include <cmath>

#include "common/input_error.h"
#include "common/message_text.h"
#include "sim/scene/pose_yaml.h"

namespace kitchensim::sim {
namespace {

// A normal's mean +- this many standard deviations must lie in the valid range.
constexpr double kNormalSigmas = 6.0;

}  // namespace

double RandomScalar::Sample(RandomStream& random) const {
  double v = a;
  switch (kind) {
    case Kind::kFixed:
      return a;
    case Kind::kUniform:
      v = random.Uniform(a, b);
      break;
    case Kind::kNormal:
      v = random.Normal(a, b);
      break;
  }
  if (!(v >= valid_lo && v <= valid_hi)) {
    throw InputError(file, line, key,
                     "the value drawn, " + FormatNumber(v) + ", lies outside the valid range " +
                         FormatRange(valid_lo, valid_hi, unit) + " (" +
                         (kind == Kind::kNormal ? "normal with mean " : "uniform in [") +
                         FormatNumber(a) + (kind == Kind::kNormal ? ", sd " : ", ") +
                         FormatNumber(b) + (kind == Kind::kNormal ? ")" : "])"));
  }
  return v;
}

void RandomScalar::Scale(double factor) {
  a *= factor;
  b *= factor;
  valid_lo *= factor;
  valid_hi *= factor;
}

RandomScalar ReadRandomScalar(const YamlNode& node, double lo, double hi, std::string_view unit) {
  RandomScalar r;
  if (node.IsScalar()) {
    r = RandomScalar::Fixed(node.AsDoubleIn(lo, hi, unit));
  } else {
    if (!node.IsMap()) node.Fail("expected a number, {uniform: [lo, hi]} or {normal: [mean, sd]}");
    node.ExpectKeys({"uniform", "normal"});
    if (node.size() != 1) node.Fail("expected exactly one of uniform and normal");
    const std::string range = FormatRange(lo, hi, unit);
    if (auto u = node.Find("uniform")) {
      const auto v = u->AsDoubles(2);
      if (v[0] > v[1]) u->Fail("expected lo <= hi in [lo, hi]");
      if (v[0] < lo || v[1] > hi) {
        u->Fail("expected a uniform distribution inside the valid range " + range + ", found [" +
                FormatNumber(v[0]) + ", " + FormatNumber(v[1]) + "]");
      }
      r.kind = RandomScalar::Kind::kUniform;
      r.a = v[0];
      r.b = v[1];
    } else {
      const YamlNode n = node.Get("normal");
      const auto v = n.AsDoubles(2);
      if (v[1] < 0) n.Fail("expected a non-negative standard deviation");
      if (v[0] - kNormalSigmas * v[1] < lo || v[0] + kNormalSigmas * v[1] > hi) {
        n.Fail(
            "expected a normal distribution whose mean +- 6 standard deviations lie inside the "
            "valid range " +
            range + ", found mean " + FormatNumber(v[0]) + ", sd " + FormatNumber(v[1]));
      }
      r.kind = RandomScalar::Kind::kNormal;
      r.a = v[0];
      r.b = v[1];
    }
  }
  r.valid_lo = lo;
  r.valid_hi = hi;
  r.unit = std::string(unit);
  r.file = node.file();
  r.line = node.line();
  r.key = node.key_path();
  return r;
}

std::array<RandomScalar, 3> ReadRandomVector3(const YamlNode& node, double lo, double hi,
                                              std::string_view unit) {
  const auto e = node.Elements();
  if (e.size() != 3) node.Fail("expected a list of 3 values");
  return {ReadRandomScalar(e[0], lo, hi, unit), ReadRandomScalar(e[1], lo, hi, unit),
          ReadRandomScalar(e[2], lo, hi, unit)};
}

RandomPose ReadRandomPose(const YamlNode& node) {
  if (!node.IsMap()) node.Fail("expected a pose map with xyz and rpy or rpy_deg");
  node.ExpectKeys({"xyz", "rpy", "rpy_deg"});
  if (node.Has("rpy") && node.Has("rpy_deg")) node.Fail("give at most one of rpy and rpy_deg");
  RandomPose pose;
  for (auto& r : pose.rpy) r = RandomScalar::Fixed(0.0);
  for (auto& x : pose.xyz) x = RandomScalar::Fixed(0.0);
  if (auto xyz = node.Find("xyz"))
    pose.xyz = ReadRandomVector3(*xyz, -kMaxPositionM, kMaxPositionM, "m");
  if (auto rpy = node.Find("rpy")) pose.rpy = ReadRandomVector3(*rpy, -1e3, 1e3, "rad");
  if (auto rpy = node.Find("rpy_deg")) {
    pose.rpy = ReadRandomVector3(*rpy, -1e5, 1e5, "deg");
    for (auto& r : pose.rpy) {
      r.Scale(M_PI / 180.0);
      r.unit = "rad";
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
