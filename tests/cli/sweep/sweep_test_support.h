#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/app.h"

namespace kitchensim::cli::testing {

namespace fs = std::filesystem;

inline int RunCli(std::vector<std::string> args, std::string* out = nullptr,
                  std::string* err = nullptr) {
  args.insert(args.begin(), "kitchensim");
  std::ostringstream o, e;
  const int code = RunCommandLine(args, o, e);
  if (out) *out = o.str();
  if (err) *err = e.str();
  return code;
}

/// A folder per test (ctest runs the tests of one binary in parallel processes) holding a tiny
/// scenario: the kitchen, 0.5 s, one mug dropped at a random time.
class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "kitchensim_sweep" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    Write(
        "scenario.yaml",
        "scene: " + (fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml").string() + R"(
seed: 1
duration_s: 0.5
physics: {solver_iterations: 10}
disturbances:
  - drop:
      node: white_mug
      time: {uniform: [0.1, 0.3]}
      pose: {xyz: [0.4, -0.45, 1.2]}
)");
  }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

}  // namespace kitchensim::cli::testing
