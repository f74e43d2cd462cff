#include "common/input_limits.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.h"
#include "tests/input_error_of.h"

namespace kitchensim {
namespace {

std::string Repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

using testing_support::InputErrorOf;

TEST(InputLimitsTest, FlowNestingIsCountedWhereItPassesTheLimit) {
  // the map of "a:" is one level, its 99 lists the rest
  CheckYamlNesting("a: " + Repeat("[", 99) + Repeat("]", 99) + "\n", "f.yaml");
  const InputError e =
      InputErrorOf([] { CheckYamlNesting("a: 1\nb: " + Repeat("[", 101) + "\n", "f.yaml"); });
  EXPECT_EQ(e.file(), "f.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "nesting");
}

TEST(InputLimitsTest, BlockNestingByIndentationAndCompactSequences) {
  std::string deep;
  for (int i = 0; i < 120; ++i) deep += std::string(i, ' ') + "k:\n";
  EXPECT_EQ(InputErrorOf([&] { CheckYamlNesting(deep, "f.yaml"); }).line(), 101);
  EXPECT_EQ(InputErrorOf([] { CheckYamlNesting(Repeat("- ", 150) + "x\n", "f.yaml"); }).line(), 1);
}

TEST(InputLimitsTest, BracketsInsideQuotesCommentsAndBlockScalarsDoNotCount) {
  const std::string text = "a: '" + Repeat("[", 200) + "'\nb: \"" + Repeat("{", 200) +
                           "\"\nc: 1 # " + Repeat("[", 200) + "\nd: |\n  " + Repeat("[", 200) +
                           "\n  " + Repeat("{", 200) + "\ne: don't [1, 2]\n";
  CheckYamlNesting(text, "f.yaml");
}

TEST(InputLimitsTest, TheShippedAssetsNestFarBelowTheLimit) {
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NO_THROW(CheckYamlNesting(text, entry.path().string(), 20)) << entry.path();
  }
}

TEST(InputLimitsTest, BracketNestingOfJsonOrRules) {
  CheckBracketNesting("{\"a\": \"" + Repeat("[", 500) + "\"}", "f.json", "[{", "]}");
  const InputError e = InputErrorOf(
      [] { CheckBracketNesting("{\n\n" + Repeat("[", 200), "f.json", "[{", "]}", 100); });
  EXPECT_EQ(e.line(), 3);
}

TEST(InputLimitsTest, FilesLargerThanTheLimitAreRefusedBeforeReading) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "ks_limits_test.txt";
  {
    std::ofstream out(path);
    out << std::string(2048, 'x');
  }
  EXPECT_EQ(ReadInputFile(path, 4096, "test").size(), 2048u);
  const InputError e = InputErrorOf([&] { ReadInputFile(path, 1024, "scene"); });
  EXPECT_EQ(e.key(), "size");
  EXPECT_NE(std::string(e.what()).find("a scene file may hold at most 1 KiB"), std::string::npos)
      << e.what();
  std::filesystem::remove(path);
  EXPECT_NE(InputErrorOf([&] { ReadInputFile(path, 1024, "scene"); })
                .message()
                .find("scene file not found"),
            std::string::npos);
  EXPECT_NE(
      InputErrorOf([] { ReadInputFile(std::filesystem::temp_directory_path(), 1024, "scene"); })
          .message()
          .find("found a folder"),
      std::string::npos);
}

}  // namespace
}  // namespace kitchensim
