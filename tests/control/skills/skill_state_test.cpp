#include "control/skills/skill_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/input_error.h"

namespace kitchensim::control {
namespace {

const std::string kSkills = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/skills";

// Camera features: illumination [0, 1], noise [m], range normalised to the working range.
ResourceReading Camera(double illumination, double noise_m, double range) {
  return {true, true, {{"illumination", illumination}, {"noise", noise_m}, {"range", range}}};
}
ResourceReading ForceTorque(double snr_db, double saturation) {
  return {true, true, {{"snr", snr_db}, {"saturation", saturation}}};
}

const SkillUtility& Find(const std::vector<SkillUtility>& all, const std::string& name) {
  for (const SkillUtility& u : all) {
    if (u.skill == name) return u;
  }
  throw std::out_of_range(name);
}

// The shipped rule bases are zero-order Takagi-Sugeno: at the inputs chosen here the qualities
// are exact constants (1, 0.5, 0.6; see rule_base_test.cpp), so products are exact to rounding.
TEST(SkillStateTest, Ps4IsTheBestCameraTimesTheForceTorqueSensorThroughTheFuzzyRules) {
  const SkillLibrary library = SkillLibrary::LoadDirectory(kSkills);
  SkillState state(library);
  ResourceReadings readings;
  readings["head_stereo_camera"] = Camera(0.8, 0.0095, 0.5);  // q = 0.5 (noise halfway)
  readings["palm_camera"] = Camera(0.8, 0.001, 0.5);          // q = 1 ...
  readings["palm_camera"].link_up = false;                    // ... but the link is down
  readings["wrist_force_torque"] = ForceTorque(14.0, 0.2);    // q = 0.6 (medium SNR)
  const auto& utilities = state.Evaluate(readings);
  const SkillUtility& place = Find(utilities, "place_with_contact");
  EXPECT_NEAR(place.efficiency, 0.5 * 0.6, 1e-12);  // max(0.5, 0) * 0.6
  EXPECT_NEAR(place.utility, 0.3, 1e-12);           // a = 1
  ASSERT_EQ(place.resources.size(), 3u);
  EXPECT_FALSE(place.resources[1].available);
  EXPECT_TRUE(std::isnan(place.resources[1].quality));

  // the palm camera comes back: it is the better of the two cooperative cameras
  readings["palm_camera"].link_up = true;
  EXPECT_NEAR(Find(state.Evaluate(readings), "place_with_contact").efficiency, 0.6, 1e-12);
}

TEST(SkillStateTest, CaseStudyApproachUtilitiesAreAffinityTimesCameraEfficiency) {
  const SkillLibrary library = SkillLibrary::LoadDirectory(kSkills);
  SkillState state(library);
  ResourceReadings readings;
  readings["arm"] = {true, true, {}};
  readings["head_stereo_camera"] = Camera(0.8, 0.001, 0.5);  // q = 1
  readings["palm_camera"] = Camera(0.8, 0.0095, 0.5);        // q = 0.5
  auto utilities = state.Evaluate(readings);
  EXPECT_NEAR(Find(utilities, "approach_head_stereo").utility, 0.8, 1e-12);
  EXPECT_NEAR(Find(utilities, "approach_palm_camera").utility, 0.5, 1e-12);
  // closer to the object the palm camera is perfect and wins with a = 1 over 0.8
  readings["palm_camera"] = Camera(0.8, 0.001, 0.5);
  utilities = state.Evaluate(readings);
  EXPECT_NEAR(Find(utilities, "approach_palm_camera").utility, 1.0, 1e-12);
  // a resource that reports nothing is unavailable: no arm, no approach
  readings.erase("arm");
  EXPECT_EQ(Find(state.Evaluate(readings), "approach_palm_camera").utility, 0.0);
}

TEST(SkillStateTest, MemoryFactorScalesTheEfficiency) {
  const SkillLibrary library = SkillLibrary::LoadDirectory(kSkills);
  SkillState state(library);
  const std::size_t palm = library.IndexOf("approach_palm_camera");
  ResourceReadings readings{{"arm", {true, true, {}}}, {"palm_camera", Camera(0.8, 0.001, 0.5)}};
  state.OnAbort(palm);
  state.OnAbort(palm);
  EXPECT_NEAR(state.Evaluate(readings)[palm].efficiency, 0.8, 1e-12);  // m = 1 - 2 * 0.1
  state.OnSuccess(palm);
  EXPECT_NEAR(state.Evaluate(readings)[palm].memory_factor, 0.85, 1e-12);
}

TEST(SkillStateTest, AnAvailableResourceMissingAFeatureIsAnInputError) {
  const SkillLibrary library = SkillLibrary::LoadDirectory(kSkills);
  SkillState state(library);
  ResourceReadings readings{{"palm_camera", {true, true, {{"illumination", 0.5}}}}};
  EXPECT_THROW(state.Evaluate(readings), InputError);
}

TEST(SkillStateTest, AnUnknownFeatureMakesTheQualityUnknownAndTheEfficiencyZero) {
  const SkillLibrary library = SkillLibrary::LoadDirectory(kSkills);
  SkillState state(library);
  ResourceReadings readings{{"arm", {true, true, {}}},
                            {"palm_camera", Camera(0.8, std::nan(""), 0.5)}};
  const SkillUtility& palm = Find(state.Evaluate(readings), "approach_palm_camera");
  EXPECT_EQ(palm.efficiency, 0.0);
  EXPECT_TRUE(palm.resources[0].available);
}

TEST(IsFreshTest, MeasurementOlderThanTheMaximumAgeIsStale) {
  EXPECT_TRUE(IsFresh(1.00, 1.05, 0.1));
  EXPECT_FALSE(IsFresh(1.00, 1.20, 0.1));
  EXPECT_FALSE(IsFresh(std::nan(""), 1.0, 0.1));
}

}  // namespace
}  // namespace kitchensim::control
