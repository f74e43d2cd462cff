#include "common/yaml_node.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace kitchensim {
namespace {

TEST(YamlNodeTest, ReadsNumbersVectorsAndDefaults) {
  const YamlNode root = YamlNode::LoadString("a: 1.5\nb: [1, 2, 3]\nc: true\n", "t.yaml");
  EXPECT_DOUBLE_EQ(root.Get("a").AsDouble(), 1.5);
  EXPECT_EQ(root.Get("b").AsVector3(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(root.Get("c").AsBool());
  EXPECT_DOUBLE_EQ(root.GetDouble("missing", 7.0), 7.0);
}

TEST(YamlNodeTest, SyntaxErrorNamesFileAndLine) {
  try {
    YamlNode::LoadString("a: 1\nb: [1, 2\nc: 3\n", "broken.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "broken.yaml");
    EXPECT_GT(e.line(), 1);
  }
}

TEST(YamlNodeTest, UnknownKeyNamesKeyPathAndLine) {
  const YamlNode root = YamlNode::LoadString("body:\n  mass: 1\n  masss: 2\n", "s.yaml");
  try {
    root.Get("body").ExpectKeys({"mass", "friction"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "body.masss");
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(YamlNodeTest, RejectsNanAndText) {
  const YamlNode root = YamlNode::LoadString("a: .nan\nb: abc\nc: [1, 2]\n", "s.yaml");
  EXPECT_THROW(root.Get("a").AsDouble(), InputError);
  EXPECT_THROW(root.Get("b").AsDouble(), InputError);
  EXPECT_THROW(root.Get("c").AsVector3(), InputError);
  EXPECT_THROW(root.Get("nope"), InputError);
}

TEST(YamlNodeTest, ResolvesPathsAgainstTheFilesFolder) {
  const YamlNode root = YamlNode::LoadString("x: 1\n", "/data/scenes/kitchen.yaml");
  EXPECT_EQ(root.ResolvePath("../meshes/cup.obj"), "/data/meshes/cup.obj");
  EXPECT_EQ(root.ResolvePath("/abs/cup.obj"), "/abs/cup.obj");
}

TEST(YamlNodeTest, DuplicateKeysAreErrorsAtTheSecondKey) {
  try {
    YamlNode::LoadString("a: 1\nb:\n  c: 1\n  d: 2\n  c: 3\n", "dup.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.key(), "b.c");
    EXPECT_NE(e.message().find("the first is on line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(YamlNode::LoadString("x: [{k: 1, k: 2}]\n", "dup.yaml"), InputError);
}

TEST(YamlNodeTest, AnAliasInsideItsOwnAnchorIsRefusedNotFollowedForever) {
  EXPECT_THROW(YamlNode::LoadString("a: &x [1, *x]\n", "cycle.yaml"), InputError);
  // plain aliases are fine
  const YamlNode root = YamlNode::LoadString("a: &x [1, 2]\nb: *x\n", "alias.yaml");
  EXPECT_EQ(root.Get("b").AsDoubles(2)[1], 2.0);
}

TEST(YamlNodeTest, ListsOrMapsAsKeysAreRefused) {
  EXPECT_THROW(YamlNode::LoadString("? [a, b]\n: 1\n", "k.yaml"), InputError);
}

TEST(YamlNodeTest, SeedsAreFullUnsignedWithoutWrapOrSign) {
  const YamlNode root = YamlNode::LoadString(
      "max: 18446744073709551615\nover: 18446744073709551616\nneg: -1\nplus: +7\n", "s.yaml");
  EXPECT_EQ(root.Get("max").AsUint64(), 18446744073709551615ull);
  EXPECT_EQ(root.Get("plus").AsUint64(), 7u);
  try {
    root.Get("neg").AsUint64();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("negative"), std::string::npos) << e.what();
  }
  EXPECT_THROW(root.Get("over").AsUint64(), InputError);
}

TEST(YamlNodeTest, RangeErrorsNameTheRangeAndTheUnitOfTheKey) {
  const YamlNode root = YamlNode::LoadString("rate_hz: 1e12\nmass: -1\n", "r.yaml");
  try {
    root.Get("rate_hz").AsDoubleIn(30, 10000);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "expected a number in [30, 10000] Hz, found '1e12'");
  }
  try {
    root.Get("mass").AsDoubleIn(0, 100, "kg");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "expected a number in [0, 100] kg, found '-1'");
  }
  EXPECT_EQ(UnitOfKey("physics.impact_min_speed_mps"), "m/s");
  EXPECT_EQ(UnitOfKey("disturbances[0].drop.time_s"), "s");
  EXPECT_EQ(UnitOfKey("friction"), "");
}

TEST(YamlNodeTest, RawBytesAreEscapedInMessages) {
  const YamlNode root = YamlNode::LoadString("a: \"x\\x01\\x7f\"\n", "b.yaml");
  try {
    root.Get("a").AsDouble();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "expected a number, found 'x\\x01\\x7f'");
  }
}

}  // namespace
}  // namespace kitchensim
