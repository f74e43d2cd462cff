#include "sim/disturbances/random_value.h"

#include <gtest/gtest.h>

#include <string>

#include "common/input_error.h"
#include "sim/disturbances/disturbance_schedule.h"
#include "sim/scene/scene_loader.h"
#include "tests/input_error_of.h"

namespace kitchensim::sim {
namespace {

InputError ReadError(const std::string& yaml, double lo, double hi) {
  const YamlNode root = YamlNode::LoadString(yaml, "scenario.yaml");
  return testing_support::InputErrorOf([&] { ReadRandomScalar(root.Get("v"), lo, hi, "s"); });
}

TEST(RandomValueTest, AFixedValueAndADistributionAreCheckedAgainstTheSameRange) {
  EXPECT_NE(ReadError("v: -4\n", 0, 10).message().find("in [0, 10] s, found '-4'"),
            std::string::npos);
  // wholly outside: once silently clamped to 0 while the fixed value was rejected
  const InputError outside = ReadError("x: 1\nv: {uniform: [-5, -3]}\n", 0, 10);
  EXPECT_EQ(outside.line(), 2);
  EXPECT_EQ(outside.key(), "v.uniform");
  EXPECT_NE(outside.message().find("inside the valid range [0, 10] s, found [-5, -3]"),
            std::string::npos)
      << outside.what();
  EXPECT_EQ(ReadError("v: {uniform: [5, 11]}\n", 0, 10).key(), "v.uniform");
  EXPECT_NE(ReadError("v: {normal: [1, 1]}\n", 0, 10).message().find("6 standard deviations"),
            std::string::npos);
}

TEST(RandomValueTest, DistributionsInsideTheRangeDrawInsideIt) {
  const YamlNode root = YamlNode::LoadString("u: {uniform: [1, 2]}\nn: {normal: [5, 0.5]}\n", "s");
  const RandomScalar u = ReadRandomScalar(root.Get("u"), 0, 10, "s");
  const RandomScalar n = ReadRandomScalar(root.Get("n"), 0, 10, "s");
  RandomStream random(7);
  for (int i = 0; i < 1000; ++i) {
    const double a = u.Sample(random), b = n.Sample(random);
    EXPECT_TRUE(a >= 1 && a <= 2) << a;
    EXPECT_TRUE(b >= 0 && b <= 10) << b;
  }
}

TEST(RandomValueTest, ADrawOutsideTheRangeIsAnErrorAtTheDistributionsLine) {
  const YamlNode root = YamlNode::LoadString("a: 1\nn: {normal: [5, 0.5]}\n", "scenario.yaml");
  RandomScalar n = ReadRandomScalar(root.Get("n"), 0, 10, "s");
  n.valid_lo = 4.99;  // as if the range were narrower: most draws fall outside it
  n.valid_hi = 5.01;
  RandomStream random(1);
  try {
    for (int i = 0; i < 100; ++i) n.Sample(random);
    FAIL() << "no draw fell outside [4.99, 5.01]";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scenario.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "n");
    EXPECT_NE(e.message().find("lies outside the valid range [4.99, 5.01] s"), std::string::npos)
        << e.what();
  }
}

TEST(RandomValueTest, DisturbancesRejectDrawsOutsideTheirRanges) {
  MeshCache meshes;
  const Scene scene = LoadSceneFromString(R"(
nodes:
  - name: mug
    shape: {sphere: 0.04}
    body: {type: dynamic, mass: 0.3}
)",
                                          "inline.yaml", meshes);
  const auto read = [&](const std::string& yaml) {
    return ReadDisturbances(YamlNode::LoadString(yaml, "d.yaml"), scene, {"palm"});
  };
  EXPECT_THROW(read("- drop: {node: mug, time: {uniform: [-5, -3]}, pose: {xyz: [0, 0, 1]}}\n"),
               InputError);
  EXPECT_THROW(
      read("- drop: {node: mug, time: 1, pose: {xyz: [0, 0, 1]}, velocity: [0, 0, -1e4]}\n"),
      InputError);
  EXPECT_THROW(read("- sensor_drop: {sensor: palm, probability: {uniform: [0.5, 1.5]}}\n"),
               InputError);
  EXPECT_THROW(read("- light: {keyframes: [{time: 0, level: {uniform: [-1, 0.5]}}]}\n"),
               InputError);
  EXPECT_NO_THROW(read("- drop: {node: mug, time: {uniform: [1, 2]}, pose: {xyz: [0, 0, 1]}}\n"));
}

}  // namespace
}  // namespace kitchensim::sim
