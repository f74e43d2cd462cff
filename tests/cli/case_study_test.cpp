// The case study's scenarios end to end: rendering, perception, the decision unit and the arm
// on the simulated robot, through the command line as a user runs them.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios";

fs::path TestDir() {
  const fs::path dir = fs::temp_directory_path() / "kitchensim_case_study" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The names of the transitions fired, in order (events.csv rows of category `transition`).
std::vector<std::string> Transitions(const fs::path& events_csv) {
  std::istringstream in(ReadFile(events_csv));
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (cells.size() > 2 && cells[1] == "transition") out.push_back(cells[2]);
  }
  return out;
}

// A column of the last row of trace.csv.
double LastValue(const fs::path& trace_csv, const std::string& column) {
  std::istringstream in(ReadFile(trace_csv));
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  std::vector<std::string> names, cells;
  std::stringstream h(header), l(last);
  for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
  for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i) {
    if (names[i] == column) return std::stod(cells[i]);
  }
  ADD_FAILURE() << "no column " << column;
  return 0.0;
}

TEST(CaseStudyTest, PlainPickAndPlaceReachesBThroughEverySkill) {
  const fs::path dir = TestDir();
  std::string out;
  ASSERT_EQ(RunCli({"run", (kScenarios / "01_pick_and_place.yaml").string(), "--out", dir.string()},
                   &out),
            0)
      << out;
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
  // the primary task's path through the net of Fig. 8, whichever camera the approach used
  const std::vector<std::string> fired = Transitions(dir / "events.csv");
  std::vector<std::string> milestones;
  for (const std::string& t : fired) {
    for (const char* prefix :
         {"located_", "reached_", "grasped", "at_place_", "put_down_", "retreated"}) {
      if (t.rfind(prefix, 0) == 0) milestones.push_back(prefix);
    }
  }
  EXPECT_EQ(milestones, (std::vector<std::string>{"located_", "reached_", "grasped", "at_place_",
                                                  "put_down_", "retreated"}));
  // B is (0.72, -0.22) on the counter; the object stands there within 3 cm (the runner's
  // success criterion: the head stereo camera localises within about 1 cm at this range and
  // the grasp can shift the can by up to the gripper's 7 mm of play on each side)
  const fs::path trace = dir / "trace.csv";
  EXPECT_NEAR(LastValue(trace, "target_true_x_m"), 0.72, 0.03);
  EXPECT_NEAR(LastValue(trace, "target_true_y_m"), -0.22, 0.03);
  // standing on the counter (top at 0.9 m, the can's centre 6.1 cm above it)
  EXPECT_NEAR(LastValue(trace, "target_true_z_m"), 0.961, 0.005);
  EXPECT_EQ(LastValue(trace, "robot_gripper_width_m") > 0.07, true);
}

TEST(CaseStudyTest, FixedSensorPoliciesApproachWithTheirCameraAndTheSameSeedRepeats) {
  const fs::path dir = TestDir();
  const std::string scenario = (kScenarios / "01_pick_and_place.yaml").string();
  for (const char* policy : {"hand-only", "head-only"}) {
    ASSERT_EQ(RunCli({"run", scenario, "--policy", policy, "--duration", "1", "--out",
                      (dir / policy).string()}),
              1);  // one second is too short to place the object: reported as a failure
  }
  const auto hand = Transitions(dir / "hand-only" / "events.csv");
  const auto head = Transitions(dir / "head-only" / "events.csv");
  ASSERT_FALSE(hand.empty());
  ASSERT_FALSE(head.empty());
  EXPECT_EQ(hand.front(), "located_hand");
  EXPECT_EQ(head.front(), "located_head");
  ASSERT_EQ(RunCli({"run", scenario, "--policy", "head-only", "--duration", "1", "--out",
                    (dir / "again").string()}),
            1);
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
  for (const auto& [task, expected] : std::vector<std::pair<std::string, std::string>>{
           {"  object: green_can\n  place: [0.7, -0.2]\n  speed: 3\n", "speed"},
           {"  object: no_such_node\n  place: [0.7, -0.2]\n", "no scene node"},
           {"  object: green_can\n  place: [0.7]\n", "place"},
           {"  object: green_can\n  place: [0.7, -0.2]\n  policy: greedy\n", "greedy"}}) {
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
