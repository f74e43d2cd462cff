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

}  // namespace
}  // namespace kitchensim::cli
