// A task file binds the vocabulary: every name and parameter is checked at load, and an error
// names the file, the line, the key and the names it could have been.

#include "control/task/task_definition.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "control/task/vocabulary.h"

namespace kitchensim::control {
namespace {

namespace fs = std::filesystem;
const fs::path kAssets = fs::path(KITCHENSIM_SOURCE_DIR) / "assets";

// A two-place task with one skill, written to a fresh folder; tests replace one piece of it.
const char* kTask = R"(net: tiny
skills: [skills]
resources:
  arm: {kind: arm}
  eye: {kind: camera, sensors: [cam0]}
robot: {tcp: tcp, head_camera: head_left, posture_link: arm_link4}
goal: done
places:
  - {name: look, skill: looking, tokens: 1}
  - done
transitions:
  - {name: seen, from: [look], to: [done], guard: leave}
)";

const char* kSkill = R"(skill: looking
goals: [seen]
affinity: 1.0
resources:
  - column: vision
    cooperative: [{resource: eye, quality: 1.0}]
hybrid_motion:
  controller: cartesian_servo
  control_frame: W
  gains: {max_speed_mps: 0.2}
leave_condition: {condition: target_reached, parameters: {tolerance_m: 0.01}}
)";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

class TaskDefinitionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "kitchensim_task_definition" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "skills");
  }
  std::shared_ptr<const TaskDefinition> Load(const std::string& task, const std::string& skill) {
    std::ofstream(dir_ / "skills" / "looking.yaml") << skill;
    std::ofstream(dir_ / "task.yaml") << task;
    return TaskDefinition::Load(dir_ / "task.yaml", vocabulary_);
  }
  InputError Error(const std::string& task, const std::string& skill) {
    try {
      Load(task, skill);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "expected an InputError";
    return InputError("", 0, "", "");
  }

  fs::path dir_;
  const Vocabulary vocabulary_ = StandardVocabulary();
};

TEST_F(TaskDefinitionTest, ACompleteTaskBindsItsSkillAndResources) {
  const auto task = Load(kTask, kSkill);
  EXPECT_EQ(task->resources().size(), 2);
  ASSERT_EQ(task->library().skills().size(), 1u);
  EXPECT_EQ(task->skill(0).camera, task->resources().IndexOf("eye"));
  EXPECT_TRUE(task->skill(0).controller->moves());
  EXPECT_EQ(task->skill_of_place()[task->net().PlaceIndex("look")], 0);
}

// Each case breaks one name or value; the error is at its line, names the key and what it
// expected (the known names, the range and the unit).
TEST_F(TaskDefinitionTest, EveryUnknownNameOrBadValueIsAnErrorAtItsLine) {
  struct Case {
    bool in_skill;
    std::string from, to;
    std::string file_suffix;
    int line;
    std::vector<std::string> message_has;
  };
  const std::vector<Case> cases = {
      {true,
       "controller: cartesian_servo",
       "controller: warp",
       "looking.yaml",
       8,
       {"unknown controller 'warp'", "cartesian_servo", "touch_probe", "kitchensim vocabulary"}},
      {true,
       "max_speed_mps: 0.2",
       "max_sped_mps: 0.2",
       "looking.yaml",
       10,
       {"unknown parameter 'max_sped_mps'", "max_speed_mps", "min_speed_fraction"}},
      {true,
       "max_speed_mps: 0.2",
       "max_speed_mps: 9",
       "looking.yaml",
       10,
       {"expected a number from 0.001 to 5 m/s, found 9"}},
      {true,
       "condition: target_reached",
       "condition: arrived",
       "looking.yaml",
       11,
       {"unknown condition 'arrived'", "target_reached", "released"}},
      {true,
       "tolerance_m: 0.01",
       "tolerance: 0.01",
       "looking.yaml",
       11,
       {"unknown parameter 'tolerance'", "tolerance_m"}},
      {true,
       "resource: eye",
       "resource: ear",
       "looking.yaml",
       6,
       {"unknown resource 'ear'", "arm, eye"}},
      {true, "control_frame: W", "control_frame: H", "looking.yaml", 9, {"works in frame W"}},
      {false,
       "guard: leave}",
       "guard: {condition: seen_it}}",
       "task.yaml",
       12,
       {"unknown condition 'seen_it'", "camera_occluded", "fallen_object"}},
      {false,
       "guard: leave}",
       "guard: {condition: camera_occluded, resource: nose}}",
       "task.yaml",
       12,
       {"expected one of arm, eye", "'nose'"}},
      {false,
       "guard: leave}",
       "guard: {condition: camera_occluded}}",
       "task.yaml",
       12,
       {"needs 'resource'"}},
      {false,
       "guard: leave}",
       "guard: {event: thunder}}",
       "task.yaml",
       12,
       {"unknown event 'thunder'", "sound"}},
      {false,
       "guard: leave}",
       "guard: leave, effects: [teleport]}",
       "task.yaml",
       12,
       {"unknown effect 'teleport'", "target_fallen_object", "note"}},
      {false,
       "guard: leave}",
       "guard: leave, effects: [{effect: note}]}",
       "task.yaml",
       12,
       {"needs 'text'"}},
      {false,
       "eye: {kind: camera, sensors: [cam0]}",
       "eye: {kind: camera, sensors: [cam0, c1]}",
       "task.yaml",
       5,
       {"names 1 sensor"}},
      {false,
       "eye: {kind: camera",
       "eye: {kind: lidar",
       "task.yaml",
       5,
       {"expected one of camera, stereo_camera"}},
      {false,
       "robot: {tcp: tcp,",
       "robot: {tcp: tcp, reach_m: -1,",
       "task.yaml",
       6,
       {"from 0.05 to 10 m, found -1"}},
      {false, "to: [done]", "to: [gone]", "task.yaml", 12, {"unknown place 'gone'"}},
      {false,
       "{name: look, skill: looking",
       "{name: look, skill: peeking",
       "task.yaml",
       9,
       {"unknown skill 'peeking'"}},
  };
  for (const Case& c : cases) {
    const InputError e = c.in_skill ? Error(kTask, Replace(kSkill, c.from, c.to))
                                    : Error(Replace(kTask, c.from, c.to), kSkill);
    const std::string what = e.what();
    EXPECT_NE(e.file().find(c.file_suffix), std::string::npos) << c.to << ": " << what;
    EXPECT_EQ(e.line(), c.line) << c.to << ": " << what;
    for (const std::string& m : c.message_has) {
      EXPECT_NE(what.find(m), std::string::npos) << c.to << ": '" << m << "' not in " << what;
    }
  }
}

TEST_F(TaskDefinitionTest, ANamedConditionTakesItsParametersInTheConditionsSection) {
  const std::string task = Replace(kTask, "goal: done",
                                   "conditions:\n  blocked: {condition: camera_occluded, "
                                   "resource: eye}\ngoal: done");
  EXPECT_NO_THROW(Load(Replace(task, "guard: leave}", "guard: {condition: blocked}}"), kSkill));
  const InputError e =
      Error(Replace(task, "guard: leave}", "guard: {condition: blocked, resource: arm}}"), kSkill);
  EXPECT_NE(std::string(e.what()).find("its parameters are given there"), std::string::npos);
}

TEST_F(TaskDefinitionTest, PoliciesNameResourcesAndNotTheBuiltInNames) {
  const std::string with = Replace(kTask, "goal: done",
                                   "policies:\n  blind: {decision: global, ignore: [eye]}\n"
                                   "goal: done");
  const auto task = Load(with, kSkill);
  ASSERT_TRUE(task->FindPolicy("blind"));
  EXPECT_EQ(task->FindPolicy("blind")->decision, decision::DecisionPolicy::kGlobal);
  EXPECT_EQ(task->FindPolicy("blind")->ignored_resources, std::vector<int>{1});
  const InputError twice =
      Error(Replace(kTask, "goal: done", "policies:\n  local: {}\ngoal: done"), kSkill);
  EXPECT_NE(std::string(twice.what()).find("defined already"), std::string::npos);
}

TEST(ShippedTaskTest, TheCaseStudyLoadsEverySkillWithItsVocabulary) {
  const auto task = TaskDefinition::Load(kAssets / "tasks/case_study.yaml", StandardVocabulary());
  for (std::size_t s = 0; s < task->library().skills().size(); ++s) {
    EXPECT_TRUE(task->skill(static_cast<int>(s)).controller) << s;
    EXPECT_TRUE(task->skill(static_cast<int>(s)).leave) << s;
  }
  // the corrective moves watch the camera they correct for, by their `activate` command
  const int lateral = task->library().IndexOf("move_lateral");
  EXPECT_EQ(task->skill(lateral).camera, task->resources().IndexOf("head_stereo_camera"));
  EXPECT_TRUE(task->skill(lateral).controller->corrective());
  // every condition guard is bound
  for (std::size_t t = 0; t < task->net().transitions().size(); ++t) {
    if (task->net().transitions()[t].guard.kind == petri::GuardKind::kCondition) {
      EXPECT_TRUE(task->transition(static_cast<int>(t)).condition)
          << task->net().transitions()[t].name;
    }
  }
}

TEST(VocabularyTest, TheListingNamesEveryEntryWithItsParametersAndUnits) {
  const Vocabulary v = StandardVocabulary();
  const std::string text = DescribeVocabulary(v);
  for (const auto& e : v.controllers()) EXPECT_NE(text.find("  " + e.name), std::string::npos);
  for (const auto& e : v.conditions()) EXPECT_NE(text.find("  " + e.name), std::string::npos);
  for (const auto& e : v.effects()) EXPECT_NE(text.find("  " + e.name), std::string::npos);
  EXPECT_NE(text.find("max_speed_mps (gains, number [m/s], 0.001 to 5, default 0.15)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("sound:"), std::string::npos);
}

}  // namespace
}  // namespace kitchensim::control
