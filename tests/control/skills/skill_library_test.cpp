#include "control/skills/skill_library.h"

#include <gtest/gtest.h>

#include <string>

#include "common/input_error.h"

namespace kitchensim::control {
namespace {

const std::string kSkills = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/skills";
// names standing in for files in assets/skills, so relative rule-base paths resolve
const std::string kName = kSkills + "/inline.yaml";

// A complete skill; tests replace one field at a time.
const char* kSkill = R"(skill: probe
goals: [touched]
comparison: {parameter: time, value: 2.0}
resources:
  - column: sensing
    cooperative:
      - {resource: palm_camera, rule_base: ../fuzzy/camera_quality.fll}
hybrid_motion:
  controller: cartesian_servo
  control_frame: E
  set_points: {standoff_m: 0.01}
  gains: {kp: 1.0}
leave_condition: {condition: touched}
commands: [{command: activate, resource: palm_camera}]
)";

InputError LoadError(const std::string& text) {
  try {
    SkillLibrary::LoadStrings({{text, kName}});
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return InputError("", 0, "", "");
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(SkillLibraryTest, ShippedSkillsGiveTheCaseStudyAffinitiesFromEquationFour) {
  const SkillLibrary library = SkillLibrary::LoadDirectory(kSkills);
  // eq. (4) with k = 1 on positional errors 4 mm (palm) and 5 mm (head stereo): 1 and 0.8;
  // place_blind: k = 0.5, 5 s against 3 s: 1 - 0.5 * 2 / 5 = 0.8
  EXPECT_NEAR(library.affinity(library.IndexOf("approach_palm_camera")), 1.0, 1e-12);
  EXPECT_NEAR(library.affinity(library.IndexOf("approach_head_stereo")), 0.8, 1e-12);
  EXPECT_NEAR(library.affinity(library.IndexOf("place_with_contact")), 1.0, 1e-12);
  EXPECT_NEAR(library.affinity(library.IndexOf("place_blind")), 0.8, 1e-12);
  EXPECT_EQ(library.AffinityFor(library.IndexOf("place_blind"), "object_approached"), 0.0);
  // localise_touch: k = 0.5, 6 s against the 1 s of localise_stereo: 1 - 0.5 * 5 / 6
  EXPECT_NEAR(library.affinity(library.IndexOf("localise_touch")), 1.0 - 0.5 * 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(library.affinity(library.IndexOf("localise_stereo")), 1.0, 1e-12);
  // three rule files shared by six skills are loaded once each
  EXPECT_EQ(library.rule_bases().size(), 3u);
  const Skill& place = library.Get("place_with_contact");
  ASSERT_EQ(place.resources.size(), 2u);
  EXPECT_EQ(place.resources[0].cooperative.size(), 2u);
  EXPECT_EQ(place.resources[0].cooperative[0].rule_base,
            place.resources[0].cooperative[1].rule_base);
}

TEST(SkillLibraryTest, ParsesEveryPartOfTheSkill) {
  const SkillLibrary library = SkillLibrary::LoadStrings({{kSkill, kName}});
  const Skill& s = library.Get("probe");
  EXPECT_EQ(s.goals, std::vector<std::string>{"touched"});
  EXPECT_EQ(s.comparison.kind, ComparisonKind::kTime);
  EXPECT_EQ(s.comparison.value, 2.0);
  EXPECT_EQ(s.hybrid_motion.controller, "cartesian_servo");
  EXPECT_EQ(s.hybrid_motion.control_frame, "E");
  // the controller's parameters are the task vocabulary's to check: kept as written
  ASSERT_TRUE(s.hybrid_motion.set_points);
  EXPECT_EQ(s.hybrid_motion.set_points->Get("standoff_m").AsDouble(), 0.01);
  ASSERT_TRUE(s.hybrid_motion.gains);
  EXPECT_EQ(s.hybrid_motion.gains->Get("kp").AsDouble(), 1.0);
  EXPECT_EQ(s.leave_condition.condition, "touched");
  ASSERT_EQ(s.commands.size(), 1u);
  EXPECT_EQ(s.commands[0].verb, "activate");
  EXPECT_EQ(s.line, 1);
  EXPECT_EQ(library.affinity(0), 1.0);  // the only skill for its goal
}

TEST(SkillLibraryTest, ConfiguredAffinityOverridesEquationFour) {
  const std::string slow = Replace(Replace(kSkill, "skill: probe", "skill: slow_probe"),
                                   "value: 2.0}", "value: 4.0}\naffinity: 0.95");
  const SkillLibrary library = SkillLibrary::LoadStrings({{kSkill, kName}, {slow, kName}});
  EXPECT_NEAR(library.affinity(library.IndexOf("slow_probe")), 0.95, 1e-12);
  // without the override eq. (4) would give 1 - (4 - 2) / 4 = 0.5
  const std::string plain =
      Replace(Replace(kSkill, "skill: probe", "skill: slow_probe"), "value: 2.0}", "value: 4.0}");
  const SkillLibrary eq4 = SkillLibrary::LoadStrings({{kSkill, kName}, {plain, kName}});
  EXPECT_NEAR(eq4.affinity(eq4.IndexOf("slow_probe")), 0.5, 1e-12);
}

TEST(SkillLibraryTest, EveryBadFieldIsAnInputErrorWithLineAndKey) {
  struct Case {
    std::string from, to, key;
    int line;
  };
  const std::vector<Case> cases = {
      {"goals: [touched]", "goals: []", "goals", 2},
      {"parameter: time", "parameter: speed", "comparison.parameter", 3},
      {"value: 2.0", "value: -2.0", "comparison.value", 3},
      {"column: sensing", "column: 2sensing", "resources[0].column", 5},
      {"rule_base: ../fuzzy/camera_quality.fll", "rule_base: ../fuzzy/none.fll",
       "resources[0].cooperative[0].rule_base", 7},
      {"control_frame: E", "control_frame: Q", "hybrid_motion.control_frame", 10},
      {"controller: cartesian_servo", "controller: 7servo", "hybrid_motion.controller", 9},
      {"condition: touched", "condiiton: touched", "leave_condition.condiiton", 13},
      {"command: activate", "command: explode", "commands[0].command", 14},
      {"goals: [touched]", "goals: [touched]\ncolour: red", "colour", 3},
  };
  for (const Case& c : cases) {
    const InputError e = LoadError(Replace(kSkill, c.from, c.to));
    EXPECT_EQ(e.key(), c.key) << c.to << ": " << e.what();
    if (c.line > 0) {
      EXPECT_EQ(e.line(), c.line) << c.to << ": " << e.what();
    }
  }
  // the missing rule file is named, at the line of the skill file that names it (issue 18)
  const InputError missing =
      LoadError(Replace(kSkill, "../fuzzy/camera_quality.fll", "../fuzzy/none.fll"));
  EXPECT_NE(missing.message().find("none.fll' not found"), std::string::npos) << missing.what();
}

TEST(SkillLibraryTest, StructuralProblemsAreInputErrors) {
  // a skill without comparison and without override
  const std::string no_comparison =
      Replace(kSkill, "comparison: {parameter: time, value: 2.0}\n", "");
  EXPECT_NE(LoadError(no_comparison).message().find("comparison"), std::string::npos);
  // duplicate names across files
  EXPECT_THROW(SkillLibrary::LoadStrings({{kSkill, kName}, {kSkill, kName}}), InputError);
  // time against accuracy for one goal cannot be compared
  const std::string accurate = Replace(Replace(kSkill, "skill: probe", "skill: other"),
                                       "parameter: time", "parameter: accuracy");
  EXPECT_THROW(SkillLibrary::LoadStrings({{kSkill, kName}, {accurate, kName}}), InputError);
  // both a rule base and a constant quality
  EXPECT_THROW(
      SkillLibrary::LoadStrings(
          {{Replace(kSkill, "camera_quality.fll}", "camera_quality.fll, quality: 1}"), kName}}),
      InputError);
}

}  // namespace
}  // namespace kitchensim::control
