#include "cli/app.h"

#include <gtest/gtest.h>

#include <sstream>

#include "common/version.h"

namespace kitchensim::cli {
namespace {

int RunCli(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
  args.insert(args.begin(), "kitchensim");
  std::ostringstream o, e;
  const int code = RunCommandLine(args, o, e);
  if (out) *out = o.str();
  if (err) *err = e.str();
  return code;
}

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
