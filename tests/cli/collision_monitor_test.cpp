#include "cli/collision_monitor.h"

#include <gtest/gtest.h>

namespace kitchensim::cli {
namespace {

sim::RobotContact Contact(const std::string& link, const std::string& node, bool tool, double f) {
  return {link, node, tool, f};
}

TEST(CollisionMonitorTest, CountsEachContactEpisodeOnceAtTheThreshold) {
  CollisionMonitor monitor(20.0, "green_can");
  // below the threshold: a touch, not a collision
  EXPECT_TRUE(monitor.Update(0.0, {Contact("arm_link5", "counter", false, 19.0)}, {}).empty());
  const auto began = monitor.Update(0.1, {Contact("arm_link5", "counter", false, 25.0)}, {});
  ASSERT_EQ(began.size(), 1u);
  EXPECT_EQ(began[0].link, "arm_link5");
  EXPECT_EQ(began[0].node, "counter");
  EXPECT_DOUBLE_EQ(began[0].force_N, 25.0);
  // the same contact going on, even dipping to half the threshold, is the same collision
  EXPECT_TRUE(monitor.Update(0.2, {Contact("arm_link5", "counter", false, 11.0)}, {}).empty());
  EXPECT_TRUE(monitor.Update(0.3, {Contact("arm_link5", "counter", false, 40.0)}, {}).empty());
  EXPECT_EQ(monitor.count(), 1);
  EXPECT_DOUBLE_EQ(monitor.max_force_N(), 40.0);
  // after it let go, a new push is a new collision
  EXPECT_TRUE(monitor.Update(0.4, {}, {}).empty());
  EXPECT_EQ(monitor.Update(0.5, {Contact("arm_link5", "counter", false, 30.0)}, {}).size(), 1u);
  EXPECT_EQ(monitor.count(), 2);
}

TEST(CollisionMonitorTest, TheHandHandlingAnObjectIsNoCollisionButTheArmTouchingItIs) {
  CollisionMonitor monitor(20.0, "green_can");
  // the fingers squeeze the task's object, and a spare can a pad holds (T2), with 40 N
  sim::PadReading pad;
  pad.touching = "spare_green_can";
  EXPECT_TRUE(monitor
                  .Update(0.0,
                          {Contact("left_finger", "green_can", true, 40.0),
                           Contact("right_pad", "spare_green_can", true, 40.0)},
                          {pad})
                  .empty());
  // the hand knocking over the mug, and the forearm hitting the task's object, are collisions
  const auto began = monitor.Update(0.1,
                                    {Contact("left_finger", "white_mug", true, 30.0),
                                     Contact("arm_link6", "green_can", false, 30.0)},
                                    {pad});
  ASSERT_EQ(began.size(), 2u);
  EXPECT_EQ(began[0].node, "white_mug");
  EXPECT_EQ(began[1].link, "arm_link6");
}

}  // namespace
}  // namespace kitchensim::cli
