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
    ASSERT_EQ(RunCli({"run", scenario, "--policy", policy, "--duration", "0.5", "--out",
                      (dir / policy).string()}),
              1);  // half a second is too short to place the object: reported as a failure
  }
  const auto hand = Transitions(dir / "hand-only" / "events.csv");
  const auto head = Transitions(dir / "head-only" / "events.csv");
  ASSERT_FALSE(hand.empty());
  ASSERT_FALSE(head.empty());
  EXPECT_EQ(hand.front(), "located_hand");
  EXPECT_EQ(head.front(), "located_head");
  ASSERT_EQ(RunCli({"run", scenario, "--policy", "head-only", "--duration", "0.5", "--out",
                    (dir / "again").string()}),
            1);
  for (const char* f : {"trace.csv", "events.csv"}) {
    EXPECT_EQ(ReadFile(dir / "head-only" / f), ReadFile(dir / "again" / f)) << f;
  }
}

// A dropped frame shows nothing, so it is no evidence of an occluder: with a third of the stereo
// frames lost and nothing in the way, the head-only approach reaches the can without a single
// lateral correction. (Every lost frame once counted as a miss, and two in a row read as an
// occlusion: the policy ranking sweep's global runs corrected sideways for ever.)
TEST(CaseStudyTest, DroppedStereoFramesAreNoOcclusion) {
  const fs::path dir = TestDir();
  std::string scenario = ReadFile(kScenarios / "01_pick_and_place.yaml");
  const std::string scene = "scene: ../scenes/kitchen.yaml";
  scenario.replace(scenario.find(scene), scene.size(),
                   "scene: " + (kScenarios / "../scenes/kitchen.yaml").string());
  scenario +=
      "disturbances:\n"
      "  - sensor_drop: {sensor: head_left, probability: 0.3}\n"
      "  - sensor_drop: {sensor: head_right, probability: 0.3}\n";
  WriteFileAtomically(dir / "dropped.yaml", scenario);
  ASSERT_EQ(RunCli({"run", (dir / "dropped.yaml").string(), "--policy", "head-only", "--duration",
                    "7", "--out", (dir / "run").string()}),
            1);  // 7 s reach the grasp, not the place
  const auto fired = Transitions(dir / "run" / "events.csv");
  EXPECT_EQ(std::count(fired.begin(), fired.end(), "stereo_occluded"), 0);
  EXPECT_NE(std::find(fired.begin(), fired.end(), "reached_head"), fired.end());
}

// A post in the arm's way: the forearm hits it carrying the can to B, and a collision above the
// threshold fails the episode with its reason (before the time limit, which it caused).
TEST(CaseStudyTest, AnArmThatHitsSomethingFailsTheEpisode) {
  const fs::path dir = TestDir();
  const fs::path scenes = kScenarios / "../scenes";
  const fs::path robots = kScenarios / "../robots";
  WriteFileAtomically(dir / "scene.yaml",
                      "nodes:\n  - include: " + (scenes / "kitchen_room.yaml").string() +
                          "\n  - include: " + (scenes / "kitchen_props.yaml").string() + R"(
  - name: post
    pose: {xyz: [0.55, -0.15, 1.15]}
    shape: {box: [0.1, 0.1, 0.3]}
    body: {type: static}
robots:
  - name: robot
    urdf: )" + (robots / "kitchen_robot.urdf").string() +
                          "\n    pose: {xyz: [0, 0, 0]}\n");
  std::string scenario = ReadFile(kScenarios / "01_pick_and_place.yaml");
  const std::string scene = "scene: ../scenes/kitchen.yaml";
  scenario.replace(scenario.find(scene), scene.size(), "scene: scene.yaml");
  WriteFileAtomically(dir / "post.yaml", scenario);
  std::string out;
  // the forearm meets the post about 6.7 s in, on the way to B
  EXPECT_EQ(RunCli({"run", (dir / "post.yaml").string(), "--duration", "8", "--out",
                    (dir / "run").string()},
                   &out),
            1);
  EXPECT_NE(out.find("collision: "), std::string::npos) << out;
  EXPECT_NE(out.find(" with post"), std::string::npos) << out;
  const std::string events = ReadFile(dir / "run" / "events.csv");
  EXPECT_NE(events.find(",collision,"), std::string::npos);
}

TEST(CaseStudyTest, BadPolicyAndBadTaskKeysAreInputErrors) {
  const fs::path dir = TestDir();
  const std::string scenario = (kScenarios / "01_pick_and_place.yaml").string();
  std::string err;
  EXPECT_EQ(RunCli({"run", scenario, "--policy", "greedy", "--out", dir.string()}, nullptr, &err),
            2);
  const std::string kitchen =
      (fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml").string();
  for (const auto& [task, expected] : std::vector<std::pair<std::string, std::string>>{
           {"  object: green_can\n  place: [0.7, -0.2]\n  speed: 3\n", "speed"},
           {"  object: no_such_node\n  place: [0.7, -0.2]\n", "no scene node"},
           {"  object: green_can\n  place: [0.7]\n", "place"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  policy: greedy\n", "greedy"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  place_step: [0.1]\n", "place_step"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  carry_height_m: 2\n", "carry_height_m"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  collision_force_n: -1\n",
            "collision_force_n"}}) {
    std::ofstream(dir / "bad.yaml") << "scene: " << kitchen << "\ntask:\n" << task;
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
