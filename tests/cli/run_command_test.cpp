#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

class RunCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test: ctest runs the tests of this binary in parallel processes
    dir_ = fs::temp_directory_path() / "kitchensim_run_command" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string Kitchen() const {
    return (fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml").string();
  }
  fs::path dir_;
};

TEST_F(RunCommandTest, DefaultScenarioWritesItsOutputs) {
  std::string out;
  // one second is too short for the case study: the task is reported unfinished (exit 1), and
  // every output is written all the same
  ASSERT_EQ(RunCli({"run", "--duration", "1", "--out", (dir_ / "default").string()}, &out), 1)
      << out;
  EXPECT_NE(out.find("time limit in"), std::string::npos) << out;
  for (const char* f : {"trace.csv", "events.csv", "run.json"}) {
    EXPECT_TRUE(fs::exists(dir_ / "default" / f)) << f;
  }
  // one row per control tick (100 Hz) plus the header
  const std::string trace = ReadFile(dir_ / "default" / "trace.csv");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 101);
  EXPECT_NE(trace.find("red_mug_x_m"), std::string::npos);
  EXPECT_NE(ReadFile(dir_ / "default" / "run.json").find("\"seed\": 1"), std::string::npos);
}

// The physics monitor (issue 18) ends the episode at its first fault and says so in every
// output: a mug starting 7 m beyond the side of a 4 m floor has left the room.
TEST_F(RunCommandTest, APhysicsFaultFailsTheEpisodeAndIsRecorded) {
  Write("room.yaml", R"(nodes:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shape: {box: [4, 4, 0.1]}
    body: {type: static}
  - name: mug
    pose: {xyz: [9, 0, 0.5]}
    shape: {cylinder: {radius: 0.04, length: 0.095}}
    body: {type: dynamic, mass: 0.3}
)");
  const auto scenario = Write("s.yaml", "scene: room.yaml\nduration_s: 1\n");
  std::string out;
  // a failed episode, not bad input (2) and not success (0)
  const int code = RunCli({"run", scenario.string(), "--out", (dir_ / "out").string()}, &out);
  EXPECT_NE(code, 0) << out;
  EXPECT_NE(code, 2) << out;
  EXPECT_NE(out.find("outcome: failed (physics: "), std::string::npos) << out;
  EXPECT_NE(out.find("mug"), std::string::npos) << out;
  // found after the first step, and nothing simulated after it
  EXPECT_NE(out.find("physics steps: 1,"), std::string::npos) << out;
  const std::string events = ReadFile(dir_ / "out" / "events.csv");
  EXPECT_NE(events.find(",physics,outside_room,mug,"), std::string::npos) << events;
  EXPECT_NE(ReadFile(dir_ / "out" / "run.json").find("physics: "), std::string::npos);
}

TEST_F(RunCommandTest, SameSeedIsByteIdenticalOtherSeedsDiffer) {
  // the kitchen world without the robot's task: a mug dropped at a random time and place, the
  // occluder sliding in, the light dimming
  const auto scenario = Write("world.yaml", "scene: " + Kitchen() + R"(
duration_s: 3
disturbances:
  - drop:
      node: white_mug
      time: {uniform: [1.0, 2.0]}
      pose: {xyz: [{uniform: [0.3, 0.5]}, {uniform: [-0.6, -0.3]}, {uniform: [1.1, 1.4]}]}
  - move:
      node: occluder_board
      waypoints:
        - {time: 0.5, pose: {xyz: [0.3, -1.6, 1.2]}}
        - {time: 2.5, pose: {xyz: [0.3, -0.2, 1.2]}}
  - light:
      keyframes:
        - {time: 0.0, level: 1.0}
        - {time: 3.0, level: 0.3}
)");
  for (const char* run : {"a", "b"}) {
    ASSERT_EQ(RunCli({"run", scenario.string(), "--seed", "7", "--duration", "3", "--out",
                      (dir_ / run).string()}),
              0);
  }
  ASSERT_EQ(RunCli({"run", scenario.string(), "--seed", "8", "--duration", "3", "--out",
                    (dir_ / "c").string()}),
            0);
  for (const char* f : {"trace.csv", "events.csv", "run.json"}) {
    EXPECT_EQ(ReadFile(dir_ / "a" / f), ReadFile(dir_ / "b" / f)) << f;
  }
  // the drop is randomised: another seed drops elsewhere, at another time
  EXPECT_NE(ReadFile(dir_ / "a" / "trace.csv"), ReadFile(dir_ / "c" / "trace.csv"));
  EXPECT_NE(ReadFile(dir_ / "a" / "events.csv"), ReadFile(dir_ / "c" / "events.csv"));
}

TEST_F(RunCommandTest, SceneCommandListsTheTree) {
  std::string out;
  ASSERT_EQ(RunCli({"scene", Kitchen()}, &out), 0);
  EXPECT_NE(out.find("red_mug"), std::string::npos);
  EXPECT_NE(out.find("dynamic 0.3 kg"), std::string::npos);
  EXPECT_NE(out.find("graspable"), std::string::npos);
}

TEST_F(RunCommandTest, ExportAfterSimulatingMovesTheDroppedProp) {
  const auto scenario = fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios/default.yaml";
  EXPECT_EQ(RunCli({"export", scenario.string(), "--out", (dir_ / "t0.glb").string()}), 0);
  EXPECT_EQ(
      RunCli({"export", scenario.string(), "--time", "3", "--out", (dir_ / "t3.glb").string()}), 0);
  EXPECT_NE(ReadFile(dir_ / "t0.glb"), ReadFile(dir_ / "t3.glb"));
}

// Malformed scenarios: exit code 2 and `file:line:` on stderr, nothing written.
struct BadScenario {
  const char* label;
  std::string body;  // after "scene: <kitchen>\n"
  int line;
};

TEST_F(RunCommandTest, MalformedScenariosExitWith2AndFileLine) {
  const std::vector<BadScenario> cases = {
      {"unknown_key", "durration_s: 3\n", 2},
      {"negative_duration", "duration_s: -1\n", 2},
      {"seed_text", "seed: abc\n", 2},
      {"unknown_node", "disturbances:\n  - drop: {node: ghost, time: 1, pose: {xyz: [0, 0, 1]}}\n",
       3},
      {"static_drop", "disturbances:\n  - drop: {node: counter, time: 1, pose: {xyz: [0, 0, 1]}}\n",
       3},
      {"bad_range",
       "disturbances:\n  - drop: {node: red_mug, time: {uniform: [3, 1]}, pose: {xyz: [0, 0, "
       "1]}}\n",
       3},
      {"unknown_sensor", "disturbances:\n  - sensor_off: {sensor: nose, from: 1, to: 2}\n", 3},
      {"probability", "disturbances:\n  - sensor_drop: {sensor: palm, probability: 1.5}\n", 3},
      {"unknown_disturbance", "disturbances:\n  - earthquake: {time: 1}\n", 3},
      {"move_static",
       "disturbances:\n  - move: {node: red_mug, waypoints: [{time: 0, pose: {xyz: [0, 0, 1]}}]}\n",
       3},
      {"physics_rate", "physics: {rate_hz: 0}\n", 2},
  };
  for (const BadScenario& c : cases) {
    const auto path = Write(std::string(c.label) + ".yaml", "scene: " + Kitchen() + "\n" + c.body);
    std::string err;
    const auto out_dir = dir_ / (std::string("out_") + c.label);
    EXPECT_EQ(RunCli({"run", path.string(), "--out", out_dir.string()}, nullptr, &err), 2)
        << c.label;
    const std::string prefix = path.string() + ":" + std::to_string(c.line) + ":";
    EXPECT_EQ(err.rfind(prefix, 0), 0u) << c.label << ": " << err;
    EXPECT_FALSE(fs::exists(out_dir)) << c.label << ": nothing may be written";
  }
  std::string err;
  EXPECT_EQ(RunCli({"run", (dir_ / "missing.yaml").string()}, nullptr, &err), 2);
  EXPECT_EQ(RunCli({"scene", (dir_ / "missing.yaml").string()}, nullptr, &err), 2);
  EXPECT_EQ(RunCli({"run", "--duration", "-3"}, nullptr, &err), 2);
}

}  // namespace
}  // namespace kitchensim::cli
