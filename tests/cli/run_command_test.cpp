#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "cli/sweep/episode_table.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/sha256.h"
#include "common/version.h"
#include "common/yaml_node.h"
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
  // one second is too short for the case study: the task is reported unfinished (exit 3, not
  // the 1 of an internal failure), and every output is written all the same
  ASSERT_EQ(RunCli({"run", "--duration", "1", "--out", (dir_ / "default").string()}, &out), 3)
      << out;
  EXPECT_NE(out.find("time limit in"), std::string::npos) << out;
  for (const char* f : {"trace.csv", "events.csv", "run.json", "summary.csv"}) {
    EXPECT_TRUE(fs::exists(dir_ / "default" / f)) << f;
  }
  // one row per control tick (100 Hz) plus the header
  const std::string trace = ReadFile(dir_ / "default" / "trace.csv");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 101);
  EXPECT_NE(trace.find("red_mug_x_m"), std::string::npos);
  EXPECT_NE(ReadFile(dir_ / "default" / "run.json").find("\"seed\": 1"), std::string::npos);
}

// A scenario named without a folder, run in its folder (its parent_path is empty): an ordinary
// command line, once an internal error in run.json's relative names.
TEST_F(RunCommandTest, AScenarioNamedWithoutAFolderRunsInItsFolder) {
  Write("bare.yaml", "scene: " + Kitchen() + "\nseed: 2\nduration_s: 0.05\n");
  const fs::path before = fs::current_path();
  fs::current_path(dir_);
  std::string out;
  const int code = RunCli({"run", "bare.yaml", "--out", "out"}, &out);
  fs::current_path(before);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(ReadFile(dir_ / "out" / "run.json").find("\"seed\": 2"), std::string::npos);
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
  // a failed episode: exit 3, not bad input (2) and not success (0)
  const int code = RunCli({"run", scenario.string(), "--out", (dir_ / "out").string()}, &out);
  EXPECT_EQ(code, 3) << out;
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

// The default case study's first second, written once for the tests that read its files.
class CaseStudyRunTest : public RunCommandTest {
 protected:
  static void SetUpTestSuite() {
    // per process: ctest runs each test of this file in a process of its own, in parallel
    run_ = fs::temp_directory_path() / "kitchensim_run_outputs" /
           ("case_study_" + std::to_string(::getpid()));
    fs::remove_all(run_);
    ASSERT_EQ(RunCli({"run", "--duration", "1", "--out", run_.string()}), 3);
  }
  static void TearDownTestSuite() { fs::remove_all(run_); }
  static fs::path run_;
};
fs::path CaseStudyRunTest::run_;

TEST_F(CaseStudyRunTest, TickTimesPrintAsTheDecimalsTheyAre) {
  const CsvTable trace = ParseCsvTable(ReadFile(run_ / "trace.csv"), "trace.csv");
  ASSERT_EQ(trace.rows.size(), 100u);
  const std::size_t time = *trace.Column("time_s");
  // tick k at k / 100 s, printed as the shortest decimal: 0.35, not 0.35000000000000003
  for (std::size_t k = 1; k <= trace.rows.size(); ++k) {
    std::string expected = k % 100 == 0 ? std::to_string(k / 100) : "0." + std::to_string(k);
    if (k < 10) expected = "0.0" + std::to_string(k);
    while (expected.find('.') != std::string::npos && expected.back() == '0') expected.pop_back();
    EXPECT_EQ(trace.rows[k - 1][time], expected) << "tick " << k;
  }
}

TEST_F(CaseStudyRunTest, AColumnNameMeansOneThing) {
  const CsvTable trace = ParseCsvTable(ReadFile(run_ / "trace.csv"), "trace.csv");
  // joint positions carry their unit; `_q` is a resource's quality only
  EXPECT_TRUE(trace.Column("robot_arm_joint1_position_rad"));
  EXPECT_TRUE(trace.Column("robot_head_tilt_joint_position_rad"));
  EXPECT_TRUE(trace.Column("robot_left_finger_joint_position_m"));
  for (const std::string& name : trace.header) {
    if (name.size() > 2 && name.compare(name.size() - 2, 2, "_q") == 0) {
      const std::string resource = name.substr(0, name.size() - 2);
      EXPECT_TRUE(trace.Column(resource + "_av") && trace.Column(resource + "_E"))
          << name << " is not a resource's quality";
    }
  }
}

TEST_F(CaseStudyRunTest, EventDetailsAreColumnsAndMissingValuesEmpty) {
  const CsvTable events = ParseCsvTable(ReadFile(run_ / "events.csv"), "events.csv");
  EXPECT_FALSE(events.Column("detail"));
  ASSERT_TRUE(events.Column("note"));
  const std::size_t category = *events.Column("category"), kind = *events.Column("kind"),
                    value = *events.Column("value"), x = *events.Column("x_m"),
                    note = *events.Column("note");
  int transitions = 0, decisions = 0;
  for (const auto& row : events.rows) {
    if (row[category] == "transition") {
      // a transition has no value and no place: empty, not 0
      EXPECT_EQ(row[value], "");
      EXPECT_EQ(row[x], "");
      ++transitions;
    }
    if (row[category] == "decision") {
      // a wait (every alternative at E*a = 0) chose nothing: no value
      if (row[kind] == "wait") {
        EXPECT_EQ(row[value], "");
      } else {
        EXPECT_NE(row[value], "") << "the chosen alternative's E*a";
      }
      EXPECT_NE(row[note], "") << "the decision's prose";
      ++decisions;
    }
  }
  EXPECT_GT(transitions, 0);
  EXPECT_GT(decisions, 0);
}

TEST_F(CaseStudyRunTest, ImpactDetailsBecomeColumns) {
  // a mug dropped at 0.2 s lands well within the second
  const auto scenario = Write("drop.yaml", "scene: " + Kitchen() + R"(
duration_s: 1
disturbances:
  - drop: {node: white_mug, time: 0.2, pose: {xyz: [0.4, -0.5, 1.2]}}
)");
  ASSERT_EQ(RunCli({"run", scenario.string(), "--out", (dir_ / "drop").string()}), 0);
  const CsvTable events = ParseCsvTable(ReadFile(dir_ / "drop" / "events.csv"), "events.csv");
  ASSERT_TRUE(events.Column("speed_mps"));
  ASSERT_TRUE(events.Column("materials"));
  const std::size_t category = *events.Column("category");
  bool impact = false;
  for (const auto& row : events.rows) {
    if (row[category] != "impact") continue;
    impact = true;
    EXPECT_GT(std::stod(row[*events.Column("speed_mps")]), 0.0);
    EXPECT_NE(row[*events.Column("materials")].find('/'), std::string::npos);
    EXPECT_EQ(row[*events.Column("note")], "");
  }
  EXPECT_TRUE(impact);
  // no task: the task's counts do not exist in the summary, so they are empty
  const CsvTable summary = ParseCsvTable(ReadFile(dir_ / "drop" / "summary.csv"), "summary.csv");
  for (const char* c : {"transitions", "switches", "task_time_s", "place_error_m"}) {
    EXPECT_EQ(summary.rows.at(0)[*summary.Column(c)], "") << c;
  }
}

TEST_F(CaseStudyRunTest, SummaryHasASweepRowsColumnsAndRunJsonItsProvenance) {
  const CsvTable summary = ParseCsvTable(ReadFile(run_ / "summary.csv"), "summary.csv");
  std::vector<std::string> expected = {"index", "policy", "seed"};
  for (const SummaryColumn& c : EpisodeSummaryColumns()) expected.push_back(c.name);
  EXPECT_EQ(summary.header, expected);
  ASSERT_EQ(summary.rows.size(), 1u);
  const auto& row = summary.rows[0];
  EXPECT_EQ(row[*summary.Column("policy")], "global");
  EXPECT_EQ(row[*summary.Column("outcome")], "failed");

  const YamlNode run = YamlNode::LoadFile(run_ / "run.json");
  EXPECT_EQ(row[*summary.Column("configuration_hash")], run.Get("configuration_hash").AsString());
  EXPECT_EQ(run.Get("version").AsString(), kVersion);
  const std::string commit = run.Get("git_commit").AsString();
  EXPECT_TRUE(std::regex_match(commit, std::regex("[0-9a-f]{40}(-dirty)?|unknown"))) << commit;
  const YamlNode config = run.Get("configuration");
  // the hash is the configuration's: recomputed from the text, it agrees
  EXPECT_EQ(config.Get("cameras").size(), 3u);
  EXPECT_EQ(config.Get("cameras").Elements()[0].Get("camera_matrix").size(), 9u);
  EXPECT_EQ(config.Get("task").Get("skills").size(), 17u);
  EXPECT_EQ(config.Get("disturbances").Get("drops").Elements()[0].Get("node").AsString(),
            "white_mug");
  const YamlNode draws = config.Get("disturbances").Get("draws");
  EXPECT_EQ(draws.Get("drop[0].time").AsDouble(),
            run.Get("sampled").Get("drop[0].time").AsDouble());
  // every input with its content hash, as sha256sum would print it
  std::set<std::string> names;
  for (const YamlNode& input : config.Get("inputs").Elements()) {
    const fs::path file =
        fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios" / input.Get("file").AsString();
    EXPECT_EQ(input.Get("sha256").AsString(), Sha256HexOfFile(file)) << file;
    names.insert(fs::path(input.Get("file").AsString()).filename());
  }
  for (const char* f : {"default.yaml", "kitchen.yaml", "kitchen_robot.urdf", "case_study.yaml",
                        "camera_quality.fll", "approach_palm_camera.yaml", "objects.yaml"}) {
    EXPECT_TRUE(names.count(f)) << f;
  }
}

TEST_F(RunCommandTest, OutputsThatCannotBeWrittenAreExitCode2WithPathAndReason) {
  std::string err;
  // a file where the run folder should be
  const auto file = Write("taken", "x");
  EXPECT_EQ(RunCli({"run", "--duration", "0.1", "--out", file.string()}, nullptr, &err), 2);
  EXPECT_NE(err.find(file.string()), std::string::npos) << err;
  EXPECT_EQ(ReadFile(file), "x");
  // a full disk: /dev/full refuses every write; /dev/null is written through, not replaced
  const std::string net = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/tasks/case_study.yaml";
  EXPECT_EQ(RunCli({"net", net, "--format", "dot", "--out", "/dev/full"}, nullptr, &err), 2);
  EXPECT_NE(err.find("/dev/full: cannot write: No space left on device"), std::string::npos) << err;
  EXPECT_EQ(RunCli({"net", net, "--format", "dot", "--out", "/dev/null"}), 0);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // the format follows the name: no GLB bytes under .obj
  EXPECT_EQ(RunCli({"export", Kitchen(), "--out", (dir_ / "a.obj").string()}, nullptr, &err), 2);
  EXPECT_NE(err.find(".glb"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "a.obj"));
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find("kitchensim-tmp"), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace kitchensim::cli
