// The numbered case-study scenarios run whole (label `scenario`: the sanitizer suite leaves them
// out, they take minutes there): rendering, perception, the decision unit and the arm on the
// simulated robot, through the command line as a user runs them.

#include <gtest/gtest.h>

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

TEST(ScenarioTest, PlainPickAndPlaceReachesBThroughEverySkill) {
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

// Fig. 12: the approach starts on the head stereo camera, switches to the palm camera as the
// hand comes over the can, and is back on stereo for the grasp.
TEST(ScenarioTest, ApproachSwitchesStereoPalmStereo) {
  const fs::path dir = TestDir();
  std::string out;
  ASSERT_EQ(
      RunCli({"run", (kScenarios / "02_approach_switching.yaml").string(), "--out", dir.string()},
             &out),
      0)
      << out;
  std::vector<std::string> approach;  // the approach's camera, each time it changes
  for (const std::string& t : Transitions(dir / "events.csv")) {
    if (t == "located_head" || t == "hand_to_head") approach.push_back("stereo");
    if (t == "located_hand" || t == "head_to_hand") approach.push_back("palm");
    if (t.rfind("reached_", 0) == 0) approach.push_back(t);
  }
  ASSERT_GE(approach.size(), 4u);
  EXPECT_EQ(approach.front(), "stereo");
  EXPECT_EQ(approach[1], "palm");
  EXPECT_EQ(approach[approach.size() - 2], "stereo");
  EXPECT_EQ(approach.back(), "reached_head");
}

}  // namespace
}  // namespace kitchensim::cli
