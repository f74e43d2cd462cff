// The second task, the paper's assembly example (sec. 2, Figs. 2 and 4), run whole from its files
// (assets/tasks/assembly.yaml, assets/scenarios/assembly_*.yaml): no C++ of its own. Label
// `scenario`, like the case study's whole episodes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "tests/cli/case_study_support.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;
using testing_support::TestDir;
using testing_support::Transitions;

const fs::path kScenarios = fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenarios";

// Columns of trace.csv as numbers (NaN where a cell is empty).
std::map<std::string, std::vector<double>> ReadTrace(const fs::path& csv,
                                                     const std::vector<std::string>& wanted) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [name, cells] : testing_support::TraceColumns(csv, wanted)) {
    for (const std::string& cell : cells) {
      out[name].push_back(cell.empty() ? std::nan("") : std::stod(cell));
    }
  }
  return out;
}

bool Fired(const std::vector<std::string>& transitions, const std::string& name) {
  return std::find(transitions.begin(), transitions.end(), name) != transitions.end();
}

struct Episode {
  int exit_code = -1;
  std::string out;
  fs::path dir;
  std::vector<std::string> transitions;
};

Episode RunEpisode(const std::string& scenario) {
  Episode e;
  e.dir = TestDir();
  e.exit_code = RunCli({"run", (kScenarios / scenario).string(), "--out", e.dir.string()}, &e.out);
  e.transitions = Transitions(e.dir / "events.csv");
  return e;
}

// The fixture's top is at 0.96 m and the can is 0.122 m tall: standing on it, its centre is at
// 1.021 m. The place point is the fixture's centre; the block leaves 2.7 cm to each side.
void ExpectOnTheFixture(const fs::path& dir) {
  auto trace =
      ReadTrace(dir / "trace.csv", {"target_true_x_m", "target_true_y_m", "target_true_z_m"});
  EXPECT_NEAR(trace.at("target_true_x_m").back(), 0.72, 0.015);
  EXPECT_NEAR(trace.at("target_true_y_m").back(), -0.25, 0.015);
  EXPECT_NEAR(trace.at("target_true_z_m").back(), 0.96 + 0.061, 0.005);
}

// Branch a with the cell working: the insert under the cell cameras, and its E is eq. (6) with
// two columns, m * max(E_cell_left, E_cell_right) * E_ft, on every tick of the episode.
TEST(AssemblyTest, TheCellCamerasAndTheWristSuperviseTheInsert) {
  const Episode e = RunEpisode("assembly_01_cell.yaml");
  ASSERT_EQ(e.exit_code, 0) << e.out;
  EXPECT_NE(e.out.find("outcome: completed"), std::string::npos) << e.out;
  EXPECT_EQ(e.transitions.front(), "located_head");
  for (const char* t : {"grasped_carry", "at_fixture", "inserted", "retreated"}) {
    EXPECT_TRUE(Fired(e.transitions, t)) << t;
  }
  EXPECT_FALSE(Fired(e.transitions, "grasped_steady"));
  ExpectOnTheFixture(e.dir);

  auto trace = ReadTrace(e.dir / "trace.csv",
                         {"insert_with_cell_cameras_E", "insert_with_cell_cameras_memory",
                          "cell_camera_left_E", "cell_camera_right_E", "wrist_force_torque_E"});
  const auto& E = trace.at("insert_with_cell_cameras_E");
  const auto& m = trace.at("insert_with_cell_cameras_memory");
  const auto& left = trace.at("cell_camera_left_E");
  const auto& right = trace.at("cell_camera_right_E");
  const auto& ft = trace.at("wrist_force_torque_E");
  // a camera that nothing reads does not render (issue 19): its columns are empty and the
  // skills that would read it see a dark reading, quality 0
  const auto dark = [](double q) { return std::isnan(q) ? 0.0 : q; };
  int seen = 0;  // ticks where a cell camera sees the can
  for (std::size_t i = 0; i < E.size(); ++i) {
    if (std::isnan(E[i])) continue;
    const double cells = std::max(dark(left[i]), dark(right[i]));
    // the trace prints 6 significant digits
    EXPECT_NEAR(E[i], m[i] * cells * ft[i], 2e-6) << "row " << i;
    if (cells > 0.5) ++seen;
  }
  EXPECT_GT(seen, 50);
}

// The cameras of the cell are cooperative: with the left one down for the whole episode the
// right one carries the column alone, and the insert goes ahead.
TEST(AssemblyTest, OneCellCameraCarriesTheColumnAlone) {
  const Episode e = RunEpisode("assembly_02_one_cell_camera.yaml");
  ASSERT_EQ(e.exit_code, 0) << e.out;
  EXPECT_TRUE(Fired(e.transitions, "inserted"));
  ExpectOnTheFixture(e.dir);
  auto trace = ReadTrace(e.dir / "trace.csv", {"cell_camera_left_E", "insert_with_cell_cameras_E"});
  const auto& left = trace.at("cell_camera_left_E");
  // down: 0 where it renders, empty where nothing reads it
  EXPECT_TRUE(std::all_of(left.begin(), left.end(), [](double q) { return !(q > 0.0); }));
  const auto& E = trace.at("insert_with_cell_cameras_E");
  EXPECT_GT(*std::max_element(E.begin(), E.end()), 0.5);
}

// Fig. 4: with the cell dark the insert after branch a has E = 0. The global decision weighs the
// whole path and carries the can steadily to place it by feel instead (branch b); the local
// decision takes branch a's better first step, waits above the fixture for an insert it may not
// start, and fails at the time limit, every file written.
TEST(AssemblyTest, TheGlobalDecisionAvoidsTheDarkCellWhereTheLocalOneFails) {
  const Episode global = RunEpisode("assembly_03_cell_dark.yaml");
  ASSERT_EQ(global.exit_code, 0) << global.out;
  for (const char* t : {"grasped_steady", "at_fixture_steady", "put_down_felt", "retreated"}) {
    EXPECT_TRUE(Fired(global.transitions, t)) << t;
  }
  EXPECT_FALSE(Fired(global.transitions, "grasped_carry"));
  ExpectOnTheFixture(global.dir);

  const Episode local = RunEpisode("assembly_04_cell_dark_local.yaml");
  EXPECT_NE(local.exit_code, 0) << local.out;
  EXPECT_NE(local.out.find("time limit in transport"), std::string::npos) << local.out;
  EXPECT_NE(ReadFile(local.dir / "events.csv").find("local at carry: waiting"), std::string::npos);
  EXPECT_TRUE(Fired(local.transitions, "grasped_carry"));
  // above the fixture: the insert is never started
  EXPECT_FALSE(Fired(local.transitions, "at_fixture"));
  EXPECT_FALSE(Fired(local.transitions, "inserted"));
  EXPECT_TRUE(fs::exists(local.dir / "trace.csv"));
}

}  // namespace
}  // namespace kitchensim::cli
