#include <gtest/gtest.h>

#include <sstream>

#include "common/version.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

TEST(AppTest, VersionPrintsTheProjectVersion) {
  std::string out;
  EXPECT_EQ(RunCli({"--version"}, &out), 0);
  EXPECT_NE(out.find(kVersion), std::string::npos);
}

TEST(AppTest, UnknownOptionIsAUsageErrorWithExitCode2) {
  std::string err;
  EXPECT_EQ(RunCli({"--no-such-option"}, nullptr, &err), 2);
  EXPECT_FALSE(err.empty());
}

TEST(AppTest, EveryCommandsHelpSaysTheExitCodes) {
  for (const char* command :
       {"run", "replay", "sweep", "merge", "scene", "export", "render", "locate", "localize",
        "listen", "fuzzy", "net", "robot", "vocabulary"}) {
    std::string out;
    EXPECT_EQ(RunCli({command, "--help"}, &out), 0) << command;
    EXPECT_NE(out.find("Exit codes: 0 the command did its job"), std::string::npos) << command;
    EXPECT_NE(out.find("3 run or replay completed an episode whose task failed"), std::string::npos)
        << command;
  }
}

}  // namespace
}  // namespace kitchensim::cli
