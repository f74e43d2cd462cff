// The case study's scenarios end to end: rendering, perception, the decision unit and the arm
// on the simulated robot, through the command line as a user runs them.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "tests/cli/case_study_support.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;
using testing_support::TestDir;
using testing_support::Transitions;

const fs::path kScenarios = fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios";

TEST(CaseStudyTest, FixedSensorPoliciesApproachWithTheirCameraAndTheSameSeedRepeats) {
  const fs::path dir = TestDir();
  const std::string scenario = (kScenarios / "01_pick_and_place.yaml").string();
  for (const char* policy : {"hand-only", "head-only"}) {
    ASSERT_EQ(RunCli({"run", scenario, "--policy", policy, "--duration", "0.3", "--out",
                      (dir / policy).string()}),
              3);  // 0.3 s is too short to place the object: reported as a failure
  }
  const auto hand = Transitions(dir / "hand-only" / "events.csv");
  const auto head = Transitions(dir / "head-only" / "events.csv");
  ASSERT_FALSE(hand.empty());
  ASSERT_FALSE(head.empty());
  EXPECT_EQ(hand.front(), "located_hand");
  EXPECT_EQ(head.front(), "located_head");
  ASSERT_EQ(RunCli({"run", scenario, "--policy", "head-only", "--duration", "0.3", "--out",
                    (dir / "again").string()}),
            3);
  for (const char* f : {"trace.csv", "events.csv"}) {
    EXPECT_EQ(ReadFile(dir / "head-only" / f), ReadFile(dir / "again" / f)) << f;
  }
}

TEST(CaseStudyTest, BadPolicyAndBadTaskKeysAreInputErrors) {
  const fs::path dir = TestDir();
  const std::string scenario = (kScenarios / "01_pick_and_place.yaml").string();
  std::string err;
  EXPECT_EQ(RunCli({"run", scenario, "--policy", "greedy", "--out", dir.string()}, nullptr, &err),
            2);
  const std::string kitchen =
      (fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml").string();
  const std::string case_study =
      (fs::path(KITCHENSIM_SOURCE_DIR) / "assets/tasks/case_study.yaml").string();
  for (const auto& [task, expected] : std::vector<std::pair<std::string, std::string>>{
           {"  object: green_can\n  place: [0.7, -0.2]\n  speed: 3\n", "speed"},
           {"  object: no_such_node\n  place: [0.7, -0.2]\n", "no scene node"},
           {"  object: green_can\n  place: [0.7]\n", "place"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  policy: greedy\n", "greedy"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  place_step: [0.1]\n", "place_step"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  carry_height_m: 2\n", "carry_height_m"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  collision_force_n: -1\n",
            "collision_force_n"}}) {
    std::ofstream(dir / "bad.yaml")
        << "scene: " << kitchen << "\ntask:\n  file: " << case_study << "\n"
        << task;
    err.clear();
    EXPECT_EQ(
        RunCli({"run", (dir / "bad.yaml").string(), "--out", (dir / "o").string()}, nullptr, &err),
        2)
        << task;
    EXPECT_NE(err.find("bad.yaml:"), std::string::npos) << err;
    EXPECT_NE(err.find(expected), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace kitchensim::cli
