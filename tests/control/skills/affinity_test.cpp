#include "control/skills/affinity.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace kitchensim::control {
namespace {

// Eq. (4) is exact arithmetic on a few doubles: 1e-12 only allows for rounding.
TEST(AffinityTest, CaseStudyHandCameraIsOptimalAndStereoCameraGetsPointEight) {
  // expected positional errors: palm camera 4 mm (optimal), head stereo 5 mm, k = 1
  EXPECT_NEAR(Affinity(0.004, 0.004, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(Affinity(0.005, 0.004, 1.0), 1.0 - (0.005 - 0.004) / 0.005, 1e-12);
  EXPECT_NEAR(Affinity(0.005, 0.004, 1.0), 0.8, 1e-12);
}

TEST(AffinityTest, GainScalesThePenalty) {
  // time 5 s against an optimal 3 s: (5 - 3) / 5 = 0.4
  EXPECT_NEAR(Affinity(5.0, 3.0, 1.0), 0.6, 1e-12);
  EXPECT_NEAR(Affinity(5.0, 3.0, 0.5), 0.8, 1e-12);
  EXPECT_NEAR(Affinity(5.0, 3.0, 0.0), 1.0, 1e-12);
}

TEST(AffinityTest, ZeroOutsideTheGoalSet) {
  EXPECT_EQ(Affinity({"object_approached"}, "object_placed", 0.004, 0.004, 1.0), 0.0);
  EXPECT_NEAR(
      Affinity({"object_placed", "object_approached"}, "object_approached", 0.005, 0.004, 1.0), 0.8,
      1e-12);
}

TEST(AffinityTest, RejectsNonPositiveParametersAndGainsOutsideTheUnitInterval) {
  EXPECT_THROW(Affinity(0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Affinity(1.0, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Affinity(1.0, 1.0, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace kitchensim::control
