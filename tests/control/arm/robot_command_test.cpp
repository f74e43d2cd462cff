#include "cli/commands/robot_command.h"

#include <gtest/gtest.h>

#include <sstream>

#include "cli/app.h"
#include "tests/common/bad_urdfs.h"

namespace kitchensim::cli {
namespace {

const std::string kShared = KITCHENSIM_SHARED_DIR;
const std::string kDefaultRobot =
    std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/kitchen_robot.urdf";

int RunCli(std::vector<std::string> args, std::string* out, std::string* err) {
  args.insert(args.begin(), "kitchensim");
  std::ostringstream o, e;
  const int code = RunCommandLine(args, o, e);
  *out = o.str();
  *err = e.str();
  return code;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RobotCommandTest, DescribesTheIiwaUnchanged) {
  std::string out, err;
  ASSERT_EQ(RunCli({"robot", kShared + "/data/robots/kuka_iiwa/model.urdf"}, &out, &err), 0) << err;
  EXPECT_TRUE(Contains(out, "robot lbr_iiwa\n"));
  // link masses 0 + 4 + 4 + 3 + 2.7 + 1.7 + 1.8 + 0.3
  EXPECT_TRUE(Contains(out, "total_mass_kg 17.5\n")) << out;
  EXPECT_TRUE(Contains(out, "moving_joints 7\n"));
  EXPECT_TRUE(Contains(out, "links 8\n"));
  EXPECT_TRUE(Contains(out, "joints 7\n"));
  EXPECT_TRUE(Contains(out, "-2.967059728 "));  // ten digits of -2.96705972839
  EXPECT_TRUE(Contains(out, "lbr_iiwa_link_0 -> lbr_iiwa_link_1"));
  EXPECT_TRUE(Contains(out, "chains 1 "));
  EXPECT_TRUE(Contains(out, "frames 0 "));
}

TEST(RobotCommandTest, DescribesTheBananaProp) {
  std::string out, err;
  ASSERT_EQ(RunCli({"robot", kShared + "/data/objects/YcbBanana/model.urdf"}, &out, &err), 0)
      << err;
  EXPECT_TRUE(Contains(out, "total_mass_kg 0.066\n")) << out;
  EXPECT_TRUE(Contains(out, "links 1\n"));
  EXPECT_TRUE(Contains(out, "joints 0\n"));
  EXPECT_TRUE(Contains(out, "moving_joints 0\n"));
}

TEST(RobotCommandTest, DescribesTheDefaultRobotsMounts) {
  std::string out, err;
  ASSERT_EQ(RunCli({"robot", kDefaultRobot}, &out, &err), 0) << err;
  // seven arm joints, the gripper drive and the head's two: the right finger mimics the left
  EXPECT_TRUE(Contains(out, "moving_joints 10\n"));
  EXPECT_TRUE(Contains(out, "mimics left_finger_joint x1 + 0\n")) << out;
  EXPECT_TRUE(Contains(out, "frames 6 "));
  for (const char* frame : {"wrist_ft", "palm", "tcp", "head_left", "head_right", "head_mics"}) {
    EXPECT_TRUE(Contains(out, std::string("\n  ") + frame + " ")) << frame;
  }
  // the chain to the tcp crosses the seven arm joints
  EXPECT_TRUE(Contains(out,
                       "-> tcp  [7 arm_joint1 arm_joint2 arm_joint3 arm_joint4 arm_joint5 "
                       "arm_joint6 arm_joint7]"))
      << out;
}

TEST(RobotCommandTest, HasHelp) {
  std::string out, err;
  EXPECT_EQ(RunCli({"robot", "--help"}, &out, &err), 0);
  EXPECT_TRUE(Contains(out, "--package-path"));
}

class BadUrdfCommandTest : public ::testing::TestWithParam<testing_support::BadUrdf> {};

TEST_P(BadUrdfCommandTest, ExitsWithCode2AndNamesFileAndLine) {
  const auto& bad = GetParam();
  const auto file = testing_support::WriteBadUrdf(bad, "kitchensim_arm_bad_urdf_cli");
  std::string out, err;
  EXPECT_EQ(RunCli({"robot", file.string()}, &out, &err), 2);
  const std::string where =
      bad.line > 0 ? file.string() + ":" + std::to_string(bad.line) + ": " : file.string() + ": ";
  EXPECT_EQ(err.rfind(where, 0), 0u) << err;
  EXPECT_TRUE(Contains(err, bad.message_part)) << err;
}

INSTANTIATE_TEST_SUITE_P(AllKinds, BadUrdfCommandTest,
                         ::testing::ValuesIn(testing_support::BadUrdfs()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace kitchensim::cli
