#include "control/skills/memory_factor.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace kitchensim::control {
namespace {

// Sums of the configured steps: 1e-12 only allows for rounding.
TEST(MemoryFactorTest, SequenceOfAbortsAndSuccessesWithTheDefaults) {
  MemoryFactor m;
  EXPECT_EQ(m.value(), 1.0);
  m.OnSuccess();  // already at the maximum
  EXPECT_EQ(m.value(), 1.0);
  m.OnAbort();
  EXPECT_NEAR(m.value(), 0.9, 1e-12);
  m.OnAbort();
  EXPECT_NEAR(m.value(), 0.8, 1e-12);
  m.OnSuccess();
  EXPECT_NEAR(m.value(), 0.85, 1e-12);
  for (int i = 0; i < 10; ++i) m.OnAbort();  // clamped at the minimum
  EXPECT_NEAR(m.value(), 0.5, 1e-12);
  m.OnSuccess();
  m.OnSuccess();
  EXPECT_NEAR(m.value(), 0.6, 1e-12);
  for (int i = 0; i < 20; ++i) m.OnSuccess();  // clamped at the maximum
  EXPECT_NEAR(m.value(), 1.0, 1e-12);
  m.OnAbort();
  m.Reset();
  EXPECT_EQ(m.value(), 1.0);
}

TEST(MemoryFactorTest, ConfiguredBoundsAndSteps) {
  MemoryFactor m({0.8, 0.2, 0.9, 0.3, 0.2});
  m.OnAbort();
  EXPECT_NEAR(m.value(), 0.5, 1e-12);
  m.OnAbort();
  EXPECT_NEAR(m.value(), 0.2, 1e-12);
  m.OnAbort();
  EXPECT_NEAR(m.value(), 0.2, 1e-12);
  for (int i = 0; i < 5; ++i) m.OnSuccess();
  EXPECT_NEAR(m.value(), 0.9, 1e-12);
}

TEST(MemoryFactorTest, RejectsInconsistentBounds) {
  EXPECT_THROW(MemoryFactor({1.0, 0.5, 0.9, 0.1, 0.05}), std::invalid_argument);  // initial > max
  EXPECT_THROW(MemoryFactor({1.0, 0.5, 1.2, 0.1, 0.05}), std::invalid_argument);  // max > 1
  EXPECT_THROW(MemoryFactor({1.0, 0.5, 1.0, -0.1, 0.05}), std::invalid_argument);
}

}  // namespace
}  // namespace kitchensim::control
