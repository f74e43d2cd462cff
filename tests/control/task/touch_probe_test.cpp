#include "control/task/touch_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace kitchensim::control {
namespace {

// A scripted hand over a counter with an upright can of radius 33 mm (or none): the tcp goes where
// it is sent, the gripper opens or closes in one tick, and the pads (open 80 mm apart, 18 mm
// wide, 4 mm thick) meet the can as flat plates meet a cylinder.
struct ScriptedHand {
  static constexpr double kRadius = 0.033;
  static constexpr double kOpenHalf = 0.04;
  static constexpr double kPadHalf = 0.009;
  static constexpr double kPadThickness = 0.004;
  std::optional<Eigen::Vector2d> can;
  Eigen::Vector3d p_WE{0.5, 0.0, 1.2};
  GripperState state = GripperState::kIdle;
  double width = 0.0;
  int closes = 0;

  TouchProbeInput Reading() const {
    TouchProbeInput in;
    in.p_WE = p_WE;
    in.gripper = state;
    in.contact_width_m = width;
    // a pad coming down on the can's top (the tcp below its top) pushes the wrist up
    if (can && p_WE.z() < 1.03 && state == GripperState::kOpen) {
      const Eigen::Vector2d d = *can - p_WE.head<2>();
      for (const double pad_y : {kOpenHalf, -kOpenHalf}) {
        const double gap_y = std::abs(d.y() - pad_y) - kPadThickness / 2;
        if (std::abs(d.x()) < kPadHalf + kRadius && gap_y < kRadius) in.f_z_N = 10.0;
      }
    }
    return in;
  }
  void Apply(const TouchProbeOutput& out) {
    p_WE = out.p_WD;
    if (out.gripper == TouchProbeOutput::Gripper::kOpen) state = GripperState::kOpen;
    if (out.gripper != TouchProbeOutput::Gripper::kClose) return;
    ++closes;
    state = GripperState::kClosedEmpty;
    if (!can) return;
    const Eigen::Vector2d d = *can - p_WE.head<2>();
    const double off_x = std::abs(d.x()) - kPadHalf;  // axis beyond the pads' edge
    if (std::abs(d.y()) > kOpenHalf || off_x >= kRadius) return;
    // the closing pads centre the can along y; the chord they meet it at
    width = off_x <= 0 ? 2 * kRadius : 2 * std::sqrt(kRadius * kRadius - off_x * off_x);
    state = GripperState::kHolding;
    can->y() = p_WE.y();
  }
};

// The grasp height over the expected point 0.72, 0.08 (the case study's A)
const Eigen::Vector3d kExpected(0.72, 0.08, 0.987);

int ProbeUntilFound(TouchProbe& probe, ScriptedHand& hand, int ticks) {
  int t = 0;
  for (; t < ticks && !probe.found(); ++t) hand.Apply(probe.Step(hand.Reading()));
  return t;
}

TEST(TouchProbeTest, FindsACanUnderTheExpectedPointOnTheFirstClose) {
  ScriptedHand hand;
  hand.can = kExpected.head<2>() + Eigen::Vector2d(0.004, 0.003);
  TouchProbe probe(TouchProbeOptions{}, kExpected);
  ProbeUntilFound(probe, hand, 2000);
  ASSERT_TRUE(probe.found());
  EXPECT_EQ(hand.closes, 1);
  EXPECT_NEAR(probe.p_W_found().z(), kExpected.z(), 0.004);
  // across the fingers the flat pads tell the axis only to their half width
  EXPECT_LE((probe.p_W_found().head<2>() - *hand.can).norm(), 0.009);
}

TEST(TouchProbeTest, AnOffsetCanIsFoundByTheGridAndTheChordWithinThePadsHalfWidth) {
  for (const Eigen::Vector2d& offset :
       {Eigen::Vector2d(0.0, 0.02), Eigen::Vector2d(0.03, -0.01), Eigen::Vector2d(-0.035, 0.012),
        Eigen::Vector2d(0.02, 0.024)}) {
    ScriptedHand hand;
    hand.can = kExpected.head<2>() + offset;
    TouchProbe probe(TouchProbeOptions{}, kExpected);
    ProbeUntilFound(probe, hand, 20000);
    ASSERT_TRUE(probe.found()) << offset.transpose();
    EXPECT_FALSE(probe.exhausted()) << offset.transpose();
    // along the closing axis the pads centre it; across, the pads' half width and the width
    // tolerance (a 3 mm short chord: sqrt(33^2 - 31.5^2) = 9.8 mm beyond the pad's edge)
    EXPECT_NEAR(probe.p_W_found().y(), hand.can->y(), 1e-9) << offset.transpose();
    EXPECT_LE(std::abs(probe.p_W_found().x() - hand.can->x()), 0.009 + 0.0099)
        << offset.transpose();
  }
}

TEST(TouchProbeTest, WithNothingThereEveryGridPointIsTriedOnce) {
  ScriptedHand hand;
  TouchProbe probe(TouchProbeOptions{}, kExpected);
  int ticks = 0;
  while (!probe.exhausted() && ticks < 50000) {
    hand.Apply(probe.Step(hand.Reading()));
    ++ticks;
  }
  ASSERT_TRUE(probe.exhausted());
  EXPECT_FALSE(probe.found());
  EXPECT_EQ(hand.closes, 25);  // 5 x 5 points, each closed on nothing
  EXPECT_EQ(probe.probes(), 25);
}

}  // namespace
}  // namespace kitchensim::control
