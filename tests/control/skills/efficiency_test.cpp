#include "control/skills/efficiency.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kitchensim::control {
namespace {

// Products and maxima of a few doubles: 1e-12 only allows for rounding.
TEST(ResourceEfficiencyTest, AvailabilityTimesQuality) {
  EXPECT_NEAR(ResourceEfficiency(true, 0.7), 0.7, 1e-12);
  EXPECT_EQ(ResourceEfficiency(false, 0.7), 0.0);
  EXPECT_EQ(ResourceEfficiency(true, std::nan("")), 0.0);
  EXPECT_EQ(ResourceEfficiency(true, 1.3), 1.0);
}

TEST(SkillEfficiencyTest, PaperPs4IsTheBestCameraTimesTheForceTorqueSensor) {
  // PS4: several fixed cameras (cooperative, one column) and a force-torque sensor
  // (complementary, its own column): E = m * max(0.6, 0.9, 0.3) * 0.8
  EXPECT_NEAR(SkillEfficiency({{0.6, 0.9, 0.3}, {0.8}}, 1.0), 0.72, 1e-12);
  EXPECT_NEAR(SkillEfficiency({{0.6, 0.9, 0.3}, {0.8}}, 0.9), 0.648, 1e-12);
  // the best camera fails: the next best takes over
  EXPECT_NEAR(SkillEfficiency({{0.6, 0.0, 0.3}, {0.8}}, 1.0), 0.48, 1e-12);
  // the force-torque sensor fails: no camera can make up for it
  EXPECT_EQ(SkillEfficiency({{0.6, 0.9, 0.3}, {0.0}}, 1.0), 0.0);
}

TEST(SkillEfficiencyTest, PaperStereoCameraExampleReducesToTheCameraAlone) {
  // sec. 4.2: the object's efficiency is constant 1, so E is the camera's efficiency
  EXPECT_NEAR(SkillEfficiency({{0.55}, {1.0}}, 1.0), 0.55, 1e-12);
}

TEST(SkillEfficiencyTest, NoColumnsGivesTheMemoryFactorAndAnEmptyColumnGivesZero) {
  EXPECT_NEAR(SkillEfficiency({}, 0.7), 0.7, 1e-12);
  EXPECT_EQ(SkillEfficiency({{}, {1.0}}, 1.0), 0.0);
}

}  // namespace
}  // namespace kitchensim::control
