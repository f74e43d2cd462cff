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

}  // namespace
}  // namespace kitchensim
