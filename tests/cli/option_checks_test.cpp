#include "cli/option_checks.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

const std::string kDefault = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/scenarios/default.yaml";

// The exit code and stderr of a command that must stop at its options, before any episode.
std::pair<int, std::string> Refused(std::vector<std::string> args) {
  std::string err;
  const int code = RunCli(std::move(args), nullptr, &err);
  return {code, err};
}

TEST(OptionChecksTest, DurationsMustBeFiniteAndInRange) {
  for (const char* bad : {"nan", "inf", "1e300", "-1", "0", "5s", ""}) {
    const auto [code, err] = Refused({"run", kDefault, "--duration", bad, "--out", "/nonexistent"});
    EXPECT_EQ(code, 2) << bad;
    EXPECT_EQ(
        err.rfind("<command line>: --duration: expected a number in [0.001, 1000000] s, found '" +
                      std::string(bad) + "'",
                  0),
        0u)
        << err;
  }
}

TEST(OptionChecksTest, SeedsAreWholeUnsignedNumbersWithoutWrapping) {
  for (const char* bad : {"-1", "18446744073709551616", "1.5", "0x10", "seven"}) {
    const auto [code, err] = Refused({"run", kDefault, "--seed", bad, "--out", "/nonexistent"});
    EXPECT_EQ(code, 2) << bad;
    EXPECT_NE(err.find("--seed: expected a seed, a whole number in [0, 18446744073709551615]"),
              std::string::npos)
        << err;
  }
}

TEST(OptionChecksTest, TimesJobsAndEpisodeIndices) {
  EXPECT_EQ(
      Refused({"render", kDefault, "--camera", "head_left", "--time", "nan", "--out", "x.png"})
          .first,
      2);
  EXPECT_EQ(Refused({"export", kDefault, "--time", "-3", "--out", "x.glb"}).first, 2);
  const auto [code, err] = Refused({"sweep", "nowhere.yaml", "--jobs", "100000"});
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--jobs: expected a whole number in [1, 1024], found '100000'"),
            std::string::npos)
      << err;
  EXPECT_EQ(Refused({"replay", "nowhere", "--episode", "-1"}).first, 2);
}

TEST(OptionChecksTest, ValidNumbersPass) {
  std::string text = "1.5";
  EXPECT_EQ(NumberIn("--x", 0, 2, "s")(text), "");
  text = "18446744073709551615";
  EXPECT_EQ(SeedValue("--seed")(text), "");
  text = "3";
  EXPECT_EQ(WholeNumberIn("--n", 1, 3)(text), "");
}

}  // namespace
}  // namespace kitchensim::cli
