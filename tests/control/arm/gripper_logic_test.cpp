#include "control/arm/gripper_logic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace kitchensim::control {
namespace {

// A first-order finger model: the width moves toward the target at the commanded speed and stops
// where an object of width `object` blocks it; the squeezing force rises once in contact.
struct Fingers {
  double width = 0.08;
  double object = 0.0;  // 0: nothing between the fingers
  double force = 0.0;
  void Step(const GripperCommand& command, double dt) {
    const double step =
        std::clamp(command.target_width - width, -command.max_speed * dt, command.max_speed * dt);
    width += step;
    if (object > 0.0 && width < object) {
      width = object;
      force = command.max_force;
    } else {
      force = 0.0;
    }
  }
};

constexpr double kDt = 0.01;

GripperState Simulate(GripperLogic& logic, Fingers& fingers, double seconds, bool with_force,
                      double* t) {
  for (int i = 0; i < static_cast<int>(seconds / kDt); ++i) {
    *t += kDt;
    GripperReading reading;
    reading.time = *t;
    reading.width = fingers.width;
    if (with_force) reading.force = fingers.force;
    fingers.Step(logic.Update(reading), kDt);
  }
  return logic.state();
}

TEST(GripperLogicTest, ClosingOnAnObjectDetectsContactByStall) {
  GripperLogic logic;
  Fingers fingers;
  fingers.object = 0.05;  // a 5 cm cup handle
  double t = 0.0;
  logic.Close();
  EXPECT_EQ(Simulate(logic, fingers, 0.3, false, &t), GripperState::kClosing);
  EXPECT_EQ(Simulate(logic, fingers, 1.0, false, &t), GripperState::kHolding);
  EXPECT_NEAR(logic.contact_width(), 0.05, 1e-9);
  EXPECT_TRUE(logic.holding());
}

TEST(GripperLogicTest, ForceReadingDetectsContactWithoutWaitingForAStall) {
  GripperLogic logic;
  Fingers fingers;
  fingers.object = 0.05;
  double t = 0.0;
  logic.Close();
  // 3 cm at 5 cm/s: contact after 0.6 s, one tick later the force is seen
  double contact_time = -1.0;
  for (int i = 0; i < 100 && contact_time < 0.0; ++i) {
    Simulate(logic, fingers, kDt, true, &t);
    if (logic.holding()) contact_time = t;
  }
  EXPECT_NEAR(contact_time, 0.62, 0.021);
}

TEST(GripperLogicTest, ClosingOnNothingEndsClosedEmpty) {
  GripperLogic logic;
  Fingers fingers;
  double t = 0.0;
  logic.Close();
  EXPECT_EQ(Simulate(logic, fingers, 2.0, false, &t), GripperState::kClosedEmpty);
  EXPECT_FALSE(logic.holding());
}

TEST(GripperLogicTest, ObjectSlippingOutIsLost) {
  GripperLogic logic;
  Fingers fingers;
  fingers.object = 0.05;
  double t = 0.0;
  logic.Close();
  ASSERT_EQ(Simulate(logic, fingers, 1.5, false, &t), GripperState::kHolding);
  fingers.object = 0.0;  // it slid out of the hand
  EXPECT_EQ(Simulate(logic, fingers, 0.5, false, &t), GripperState::kLost);
}

TEST(GripperLogicTest, OpensFullyOrReportsABlockedFinger) {
  GripperLogic logic;
  Fingers fingers;
  fingers.width = 0.02;
  double t = 0.0;
  logic.Open();
  EXPECT_EQ(Simulate(logic, fingers, 2.0, false, &t), GripperState::kOpen);
  EXPECT_NEAR(fingers.width, 0.08, 1e-9);

  // an obstacle stops the fingers at 6 cm while opening
  GripperLogic blocked;
  Fingers held;
  held.width = 0.02;
  t = 0.0;
  blocked.Open();
  for (int i = 0; i < 200; ++i) {
    t += kDt;
    const GripperCommand command = blocked.Update({t, held.width, std::nullopt});
    held.Step(command, kDt);
    held.width = std::min(held.width, 0.06);
  }
  EXPECT_EQ(blocked.state(), GripperState::kOpenBlocked);
}

}  // namespace
}  // namespace kitchensim::control
