// The numbered case-study scenarios, and variants of them, run whole (label `scenario`: the
// sanitizer suite leaves them out, they take minutes there): rendering, perception, the decision
// unit and the arm on the simulated robot, through the command line as a user runs them.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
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

// A numbered scenario's text made to work from another folder: its relative paths made absolute.
std::string Relocated(const std::string& file) {
  std::string scenario = ReadFile(kScenarios / file);
  for (const std::string relative : {"../scenes/", "../tasks/"}) {
    for (std::size_t at = scenario.find(relative); at != std::string::npos;
         at = scenario.find(relative, at)) {
      const std::string absolute = (kScenarios / relative).lexically_normal().string();
      scenario.replace(at, relative.size(), absolute);
      at += absolute.size();
    }
  }
  return scenario;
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

// Render on demand: while no skill can read the palm camera (the arm carries the can to B: no
// approach is active or an alternative) it renders nothing and its trace columns are empty, not
// stale; while the palm approach runs they are filled. The task still reaches B.
TEST(ScenarioTest, ACameraNoSkillReadsRendersNothingAndLeavesItsColumnsEmpty) {
  const fs::path dir = TestDir();
  std::string out;
  ASSERT_EQ(
      RunCli({"run", (kScenarios / "02_approach_switching.yaml").string(), "--out", dir.string()},
             &out),
      0)
      << out;
  const auto c = testing_support::TraceColumns(
      dir / "trace.csv", {"active_skill", "palm_camera_av", "palm_camera_E", "palm_camera_est_x_m",
                          "palm_camera_occluded"});
  ASSERT_EQ(c.size(), 5u);
  int palm_rows = 0, dark_rows = 0;
  for (std::size_t row = 0; row < c.at("active_skill").size(); ++row) {
    const bool empty = c.at("palm_camera_av")[row].empty() && c.at("palm_camera_E")[row].empty() &&
                       c.at("palm_camera_est_x_m")[row].empty() &&
                       c.at("palm_camera_occluded")[row].empty();
    if (c.at("active_skill")[row] == "approach_palm_camera") {
      ++palm_rows;
      EXPECT_FALSE(c.at("palm_camera_av")[row].empty()) << "row " << row;
    }
    if (empty) ++dark_rows;
  }
  EXPECT_GT(palm_rows, 0);
  EXPECT_GT(dark_rows, 0);
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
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

// README "Writing a task": the minimal task (six skills, one camera, no listener) runs the pick
// and place from files alone, through its own names, and only its stereo pair is rendered.
TEST(ScenarioTest, TheReadmesMinimalTaskPicksAndPlaces) {
  const fs::path dir = TestDir();
  std::string out;
  ASSERT_EQ(
      RunCli({"run", (kScenarios / "minimal_pick.yaml").string(), "--out", dir.string()}, &out), 0)
      << out;
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
  EXPECT_EQ(Transitions(dir / "events.csv"),
            (std::vector<std::string>{"located", "reached", "grasped", "arrived", "put_down_done",
                                      "done"}));
  const fs::path trace = dir / "trace.csv";
  EXPECT_NEAR(LastValue(trace, "target_true_x_m"), 0.72, 0.03);
  EXPECT_NEAR(LastValue(trace, "target_true_y_m"), -0.22, 0.03);
  const std::string header = ReadFile(trace).substr(0, ReadFile(trace).find('\n'));
  EXPECT_EQ(header.find("palm_camera"), std::string::npos);
  EXPECT_NE(header.find("localise_stereo_memory"), std::string::npos);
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

// The fixed-sensor baselines of the ranking are fixed: where the global decision switches
// stereo -> palm -> stereo (scenario 02), head-only never takes the palm camera and hand-only
// never takes the stereo camera for the approach, and both still grasp.
TEST(ScenarioTest, AFixedSensorBaselineNeverApproachesWithTheSensorItIgnores) {
  const std::map<std::string, std::vector<std::string>> never = {
      {"head-only", {"located_hand", "head_to_hand", "reached_hand"}},
      {"hand-only", {"located_head", "hand_to_head", "reached_head"}}};
  for (const auto& [policy, forbidden] : never) {
    const fs::path dir = TestDir() / policy;
    std::string out;
    RunCli({"run", (kScenarios / "02_approach_switching.yaml").string(), "--policy", policy,
            "--out", dir.string()},
           &out);
    const std::vector<std::string> fired = Transitions(dir / "events.csv");
    for (const std::string& t : forbidden) {
      EXPECT_EQ(std::count(fired.begin(), fired.end(), t), 0) << policy << " fired " << t;
    }
    EXPECT_NE(std::find(fired.begin(), fired.end(), "grasped"), fired.end()) << policy << out;
  }
}

// Runs a numbered scenario; its transitions in firing order.
std::vector<std::string> RunScenario(const std::string& file, std::string* out) {
  const fs::path dir = TestDir();
  EXPECT_EQ(RunCli({"run", (kScenarios / file).string(), "--out", dir.string()}, out), 0) << *out;
  return Transitions(dir / "events.csv");
}

int Count(const std::vector<std::string>& fired, const std::string& name) {
  return static_cast<int>(std::count(fired.begin(), fired.end(), name));
}

// Whether `names` fired in this order (other transitions in between).
bool InOrder(const std::vector<std::string>& fired, const std::vector<std::string>& names) {
  auto it = fired.begin();
  for (const std::string& n : names) {
    it = std::find(it, fired.end(), n);
    if (it == fired.end()) return false;
    ++it;
  }
  return true;
}

std::string Joined(const std::vector<std::string>& fired) {
  std::string s;
  for (const std::string& t : fired) s += t + " ";
  return s;
}

// Figs. 14 and 15: four palm-camera occlusions answered by vertical moves, the palm camera
// switched off and the stereo camera taking over, three stereo occlusions answered by lateral
// moves, and still the can at B.
TEST(ScenarioTest, OcclusionsGiveEveryCorrectionAndTheHandover) {
  std::string out;
  const auto fired = RunScenario("03_occlusions.yaml", &out);
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
  EXPECT_EQ(Count(fired, "palm_occluded"), 4) << Joined(fired);
  EXPECT_EQ(Count(fired, "palm_free"), 4) << Joined(fired);
  EXPECT_EQ(Count(fired, "stereo_occluded"), 3) << Joined(fired);
  EXPECT_EQ(Count(fired, "stereo_free"), 3) << Joined(fired);
  // the handover comes after the last palm correction and before the first stereo one
  EXPECT_TRUE(InOrder(fired, {"palm_occluded", "palm_occluded", "palm_occluded", "palm_occluded",
                              "hand_to_head", "stereo_occluded", "reached_head", "retreated"}))
      << Joined(fired);
}

// T1: the carried can slips out; the robot finds it where it fell and grasps it again.
TEST(ScenarioTest, CarriedObjectFellIsGraspedAgain) {
  std::string out;
  const auto fired = RunScenario("04_carried_object_fell.yaml", &out);
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
  const bool head = InOrder(fired, {"grasped", "TA_object_fell", "T1_carried_fell_head",
                                    "regrasped", "at_place_felt", "retreated"});
  const bool hand = InOrder(fired, {"grasped", "TA_object_fell", "T1_carried_fell_hand",
                                    "regrasped", "at_place_felt", "retreated"});
  EXPECT_TRUE(head || hand) << Joined(fired);
}

// The carried can slips out while the microphones are off: no sound reaches the listener, so
// no search takes the drop up; the transport feels the hand empty, and after 1 s the task
// localises the can again where it fell and carries it to B (without this the transport waited
// for the time limit, as it did when the listener took the landing for an alarm: seed 7).
TEST(ScenarioTest, ACarriedObjectDroppedUnheardIsLocalisedAgain) {
  const fs::path dir = TestDir();
  std::string scenario = Relocated("04_carried_object_fell.yaml");
  const std::string fault = "  - sensor_off: {sensor: gripper, from: 5.0, to: 5.3}\n";
  ASSERT_NE(scenario.find(fault), std::string::npos);
  scenario.insert(scenario.find(fault) + fault.size(),
                  "  - sensor_off: {sensor: head_mics, from: 0.0, to: 40.0}\n");
  WriteFileAtomically(dir / "deaf.yaml", scenario);
  std::string out;
  ASSERT_EQ(RunCli({"run", (dir / "deaf.yaml").string(), "--out", (dir / "run").string()}, &out), 0)
      << out;
  const auto fired = Transitions(dir / "run" / "events.csv");
  EXPECT_EQ(Count(fired, "sound_heard"), 0) << Joined(fired);
  EXPECT_TRUE(InOrder(fired, {"grasped", "dropped", "grasped", "at_place_felt", "retreated"}))
      << Joined(fired);
}

// T2: another can falls within reach; the first is placed, then the second is picked and placed
// beside it (the outcome checks both places within 3 cm).
TEST(ScenarioTest, OtherObjectFellIsPickedAfterTheFirst) {
  std::string out;
  const auto fired = RunScenario("05_other_object_fell.yaml", &out);
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
  EXPECT_TRUE(InOrder(fired, {"TA_object_fell", "T2_other_object_fell", "retreated", "next_object",
                              "grasped", "retreated"}))
      << Joined(fired);
  EXPECT_EQ(Count(fired, "retreated"), 2) << Joined(fired);
}

// T3: a mug falls, the task's object is not there: widen the search once, then resume.
TEST(ScenarioTest, NothingFoundWidensTheSearchAndResumes) {
  std::string out;
  const auto fired = RunScenario("06_nothing_found.yaml", &out);
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
  EXPECT_TRUE(InOrder(fired, {"TA_object_fell", "T3_nothing_found", "widened",
                              "T3_search_exhausted", "grasped", "retreated"}))
      << Joined(fired);
}

// T4: a can falls beyond the arm's reach: reported, and the primary task resumes.
TEST(ScenarioTest, OutOfReachIsReportedAndTheTaskResumes) {
  std::string out;
  const auto fired = RunScenario("07_out_of_reach.yaml", &out);
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
  EXPECT_TRUE(InOrder(
      fired, {"TA_object_fell", "T4_unreachable", "unreachable_reported", "grasped", "retreated"}))
      << Joined(fired);
}

// TC and TB: the alarm is looked at and noted, the clatter ignored; the task goes on.
TEST(ScenarioTest, AlarmIsNotedAndUnknownSoundIgnored) {
  std::string out;
  const auto fired = RunScenario("08_alarm_and_unknown_sound.yaml", &out);
  EXPECT_NE(out.find("outcome: completed"), std::string::npos) << out;
  EXPECT_TRUE(InOrder(fired, {"TC_alarm", "alarm_reported", "TB_unknown_sound", "retreated"}))
      << Joined(fired);
  EXPECT_EQ(Count(fired, "TA_object_fell"), 0) << Joined(fired);
}

// Localisation by touch: with the stereo camera down from the start, the decision unit hands
// the localisation to touch after 1.5 s, the hand finds the can between its pads, grasps it
// where it is and the task goes on as in 01.
TEST(ScenarioTest, StereoDownTheObjectIsFoundByTouch) {
  const fs::path dir = TestDir();
  std::string out;
  ASSERT_EQ(
      RunCli({"run", (kScenarios / "09_localise_by_touch.yaml").string(), "--out", dir.string()},
             &out),
      0)
      << out;
  const auto fired = Transitions(dir / "events.csv");
  EXPECT_EQ(fired, (std::vector<std::string>{"stereo_to_touch", "located_touch", "grasped",
                                             "at_place_felt", "put_down_felt", "retreated"}))
      << Joined(fired);
  // the pads tell the can's axis to their half width across the fingers (9 mm), so the place
  // error can be that larger than after a look
  const fs::path trace = dir / "trace.csv";
  EXPECT_NEAR(LastValue(trace, "target_true_x_m"), 0.72, 0.03);
  EXPECT_NEAR(LastValue(trace, "target_true_y_m"), -0.22, 0.03);
}

// A dropped frame shows nothing, so it is no evidence of an occluder: with a third of the stereo
// frames lost and nothing in the way, the head-only approach reaches the can without a single
// lateral correction. (Every lost frame once counted as a miss, and two in a row read as an
// occlusion: the policy ranking sweep's global runs corrected sideways for ever.)
TEST(ScenarioTest, DroppedStereoFramesAreNoOcclusion) {
  const fs::path dir = TestDir();
  std::string scenario = Relocated("01_pick_and_place.yaml");
  scenario +=
      "disturbances:\n"
      "  - sensor_drop: {sensor: head_left, probability: 0.3}\n"
      "  - sensor_drop: {sensor: head_right, probability: 0.3}\n";
  WriteFileAtomically(dir / "dropped.yaml", scenario);
  ASSERT_EQ(RunCli({"run", (dir / "dropped.yaml").string(), "--policy", "head-only", "--duration",
                    "7", "--out", (dir / "run").string()}),
            3);  // 7 s reach the grasp, not the place
  const auto fired = Transitions(dir / "run" / "events.csv");
  EXPECT_EQ(std::count(fired.begin(), fired.end(), "stereo_occluded"), 0);
  EXPECT_NE(std::find(fired.begin(), fired.end(), "reached_head"), fired.end());
}

// A post in the arm's way: the forearm hits it carrying the can to B, and a collision above the
// threshold fails the episode with its reason (before the time limit, which it caused).
TEST(ScenarioTest, AnArmThatHitsSomethingFailsTheEpisode) {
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
                          "\n    sensors: " + (robots / "kitchen_robot_sensors.yaml").string() +
                          "\n    pose: {xyz: [0, 0, 0]}\n");
  std::string scenario = Relocated("01_pick_and_place.yaml");
  const std::string scene =
      "scene: " + (kScenarios / "../scenes/").lexically_normal().string() + "kitchen.yaml";
  scenario.replace(scenario.find(scene), scene.size(), "scene: scene.yaml");
  WriteFileAtomically(dir / "post.yaml", scenario);
  std::string out;
  // the forearm meets the post about 6.7 s in, on the way to B
  EXPECT_EQ(RunCli({"run", (dir / "post.yaml").string(), "--duration", "8", "--out",
                    (dir / "run").string()},
                   &out),
            3);
  EXPECT_NE(out.find("collision: "), std::string::npos) << out;
  EXPECT_NE(out.find(" with post"), std::string::npos) << out;
  const std::string events = ReadFile(dir / "run" / "events.csv");
  EXPECT_NE(events.find(",collision,"), std::string::npos);
}

// Stereo occlusions one after the other (the occlusions-and-faults family, seed 10: six
// stereo_occluded corrections while the arm is over the can; seed 4 before the family's
// calibration errors and palm fault interval): each lateral correction goes to the same point
// beside the can. When each started from where the last one ended, four of them walked the hand
// 26 cm sideways, the arm itself hid the can and the last point was out of reach: the episode ran
// out of time in move_lateral.
TEST(ScenarioTest, StereoOcclusionsInARowDoNotWalkTheHandAway) {
  const fs::path dir = TestDir();
  std::string out;
  EXPECT_EQ(RunCli({"run", (kScenarios / "occlusions_and_faults.yaml").string(), "--seed", "10",
                    "--policy", "global", "--out", dir.string()},
                   &out),
            0)
      << out;
  const auto fired = Transitions(dir / "events.csv");
  EXPECT_GE(Count(fired, "stereo_occluded"), 3) << Joined(fired);
}

}  // namespace
}  // namespace kitchensim::cli
