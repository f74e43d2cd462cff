#include "control/arm/kinematic_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/random.h"

namespace kitchensim::control {
namespace {

constexpr double kPi = std::numbers::pi;
const std::string kDefaultRobot =
    std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/kitchen_robot.urdf";
const std::string kIiwa = std::string(KITCHENSIM_SHARED_DIR) + "/data/robots/kuka_iiwa/model.urdf";

Eigen::Isometry3d Origin(double x, double y, double z, double roll, double pitch, double yaw) {
  // URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Eigen::Isometry3d Rotation(const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return X;
}

double RotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

Eigen::VectorXd RandomConfiguration(const KinematicModel& model, RandomStream& random) {
  Eigen::VectorXd q(model.num_positions());
  for (int i = 0; i < q.size(); ++i) {
    q[i] = random.Uniform(model.lower_limits()[i], model.upper_limits()[i]);
  }
  return q;
}

// The iiwa's joint origins copied from its URDF text; all its axes are z. Composing these with
// plain Eigen is a forward kinematics independent of urdfdom and of KinematicModel.
struct Origins {
  double x, y, z, roll, pitch, yaw;
};
constexpr double kHalfPi = kPi / 2;
const Origins kIiwaOrigins[7] = {{0, 0, 0.1575, 0, 0, 0},          {0, 0, 0.2025, kHalfPi, 0, kPi},
                                 {0, 0.2045, 0, kHalfPi, 0, kPi},  {0, 0, 0.2155, kHalfPi, 0, 0},
                                 {0, 0.1845, 0, -kHalfPi, kPi, 0}, {0, 0, 0.2155, kHalfPi, 0, 0},
                                 {0, 0.081, 0, -kHalfPi, kPi, 0}};

Eigen::Isometry3d IiwaLink7ByHand(const Eigen::VectorXd& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    const Origins& o = kIiwaOrigins[i];
    X = X * Origin(o.x, o.y, o.z, o.roll, o.pitch, o.yaw) *
        Rotation(Eigen::Vector3d::UnitZ(), q[i]);
  }
  return X;
}

// The default robot's arm from scripts/make-kitchen-robot: base -> torso 0.10 up, arm mount
// (0.20, -0.18, 0.70), joint 1 0.15 above the mount, then segments 0.19 0.18 0.20 0.18 0.18 0.05
// 0.03 with axes z y z y z y z, then the tcp 0.13 beyond the flange.
Eigen::Isometry3d DefaultTcpByHand(const Eigen::VectorXd& q) {
  const double offsets[7] = {0.15, 0.19, 0.18, 0.20, 0.18, 0.18, 0.05};
  Eigen::Isometry3d X = Origin(0.20, -0.18, 0.80, 0, 0, 0);
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d axis = i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    X = X * Origin(0, 0, offsets[i], 0, 0, 0) * Rotation(axis, q[i]);
  }
  return X * Origin(0, 0, 0.03 + 0.13, 0, 0, 0);
}

class DefaultRobotTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new KinematicModel(KinematicModel::FromUrdfFile(kDefaultRobot));
  }
  static void TearDownTestSuite() { delete model_; }
  static const KinematicModel* model_;
};
const KinematicModel* DefaultRobotTest::model_ = nullptr;

TEST_F(DefaultRobotTest, HasTheArmGripperAndHeadJointsInDepthFirstOrder) {
  // the right finger mimics the left: it has no entry of its own in q
  const std::vector<std::string> expected = {
      "arm_joint1", "arm_joint2", "arm_joint3",        "arm_joint4",     "arm_joint5",
      "arm_joint6", "arm_joint7", "left_finger_joint", "head_pan_joint", "head_tilt_joint"};
  EXPECT_EQ(model_->position_names(), expected);
  EXPECT_EQ(model_->links()[0].name, "base_link");
  for (const char* frame : {"wrist_ft", "palm", "tcp", "head_left", "head_right", "head_mics"}) {
    ASSERT_TRUE(model_->FindLink(frame)) << frame;
    EXPECT_TRUE(model_->IsFrame(*model_->FindLink(frame))) << frame;
  }
  for (const char* link : {"left_pad", "right_pad", "hand", "arm_link7"}) {
    EXPECT_FALSE(model_->IsFrame(model_->LinkIndex(link))) << link;
  }
}

TEST_F(DefaultRobotTest, ChainsFromTheBaseCrossTheExpectedJoints) {
  const int base = 0;
  const KinematicChain arm = model_->Chain(base, model_->LinkIndex("tcp"));
  EXPECT_EQ(arm.position_indices, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  const KinematicChain head = model_->Chain(base, model_->LinkIndex("head_left"));
  EXPECT_EQ(head.position_indices, (std::vector<int>{8, 9}));
  // from one pad to the other: up through both fingers, which share the drive's entry
  const KinematicChain pads =
      model_->Chain(model_->LinkIndex("left_pad"), model_->LinkIndex("right_pad"));
  EXPECT_EQ(pads.position_indices, (std::vector<int>{7}));
  EXPECT_EQ(model_->links()[pads.links[pads.links.size() / 2]].name, "hand");
}

TEST_F(DefaultRobotTest, ZeroConfigurationMatchesTheUrdfOriginsComposedByHand) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model_->num_positions());
  const auto X_BL = model_->ForwardKinematics(q);
  // straight up: base 0.10 + mount 0.70 + 0.15 + 0.19 + 0.18 + 0.20 + 0.18 + 0.18 + 0.05 + 0.03
  const Eigen::Isometry3d X_Bft = X_BL[model_->LinkIndex("wrist_ft")];
  EXPECT_TRUE(X_Bft.translation().isApprox(Eigen::Vector3d(0.20, -0.18, 1.96), 1e-12));
  EXPECT_TRUE(X_Bft.linear().isIdentity(1e-12));
  const Eigen::Isometry3d X_BE = X_BL[model_->LinkIndex("tcp")];
  EXPECT_TRUE(X_BE.translation().isApprox(Eigen::Vector3d(0.20, -0.18, 2.09), 1e-12));
  // the palm camera looks along the approach axis (the hand's z, here straight up)
  const Eigen::Isometry3d X_BP = X_BL[model_->LinkIndex("palm")];
  EXPECT_TRUE(X_BP.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(X_BP.translation().isApprox(Eigen::Vector3d(0.23, -0.18, 2.05), 1e-12));
  // stereo cameras: optical convention, z forward (base x), x right (-y), y down (-z); 0.1 m apart
  const Eigen::Isometry3d X_BCl = X_BL[model_->LinkIndex("head_left")];
  const Eigen::Isometry3d X_BCr = X_BL[model_->LinkIndex("head_right")];
  Eigen::Matrix3d R_BC;
  R_BC.col(0) = -Eigen::Vector3d::UnitY();
  R_BC.col(1) = -Eigen::Vector3d::UnitZ();
  R_BC.col(2) = Eigen::Vector3d::UnitX();
  EXPECT_TRUE(X_BCl.linear().isApprox(R_BC, 1e-9));
  EXPECT_TRUE(X_BCl.translation().isApprox(Eigen::Vector3d(0.085, 0.05, 1.54), 1e-12));
  EXPECT_NEAR((X_BCl.translation() - X_BCr.translation()).norm(), 0.1, 1e-12);
  // the right camera sits at +x of the left camera's image (a standard stereo pair)
  EXPECT_NEAR((X_BCl.inverse() * X_BCr).translation().x(), 0.1, 1e-12);
  const Eigen::Isometry3d X_BM = X_BL[model_->LinkIndex("head_mics")];
  EXPECT_TRUE(X_BM.linear().isIdentity(1e-12));
  EXPECT_TRUE(X_BM.translation().isApprox(Eigen::Vector3d(0.02, 0, 1.595), 1e-12));
  // pads face each other across the closed gripper: their z axes (inward normals) are opposed
  const Eigen::Isometry3d X_Bl = X_BL[model_->LinkIndex("left_pad")];
  const Eigen::Isometry3d X_Br = X_BL[model_->LinkIndex("right_pad")];
  EXPECT_TRUE(X_Bl.linear().col(2).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(X_Br.linear().col(2).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST_F(DefaultRobotTest, ShoulderAtRightAnglesStretchesTheArmSideways) {
  // joint 1 turns the arm to face +y, joint 2 (about y) tips it over to horizontal: the tcp lies
  // 0.95 m (shoulder to tcp) from the shoulder (0.20, -0.18, 1.14) along +y
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model_->num_positions());
  q[0] = kPi / 2;
  q[1] = kPi / 2;
  const Eigen::Vector3d p_BE = model_->FramePose(q, model_->LinkIndex("tcp")).translation();
  EXPECT_TRUE(p_BE.isApprox(Eigen::Vector3d(0.20, 0.77, 1.14), 1e-12)) << p_BE.transpose();
}

TEST_F(DefaultRobotTest, RandomConfigurationsMatchTheArmComposedByHand) {
  RandomStream random(11);
  const int tcp = model_->LinkIndex("tcp");
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(*model_, random);
    const Eigen::Isometry3d X_BE = model_->FramePose(q, tcp);
    const Eigen::Isometry3d expected = DefaultTcpByHand(q);
    EXPECT_LT((X_BE.translation() - expected.translation()).norm(), 1e-12);
    EXPECT_LT(RotationDistance(X_BE.linear(), expected.linear()), 1e-9);
    // FramePose walks up from the link, ForwardKinematics down from the root: same answer
    const Eigen::Isometry3d from_all = model_->ForwardKinematics(q)[tcp];
    EXPECT_LT((from_all.translation() - X_BE.translation()).norm(), 1e-12);
  }
}

TEST_F(DefaultRobotTest, FingersOpenSymmetricallyAlongTheHandsY) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model_->num_positions());
  q[7] = 0.03;  // the gripper drive: the left finger, and the right one mimics it
  const Eigen::Isometry3d X_HL =
      model_->RelativePose(q, model_->LinkIndex("hand"), model_->LinkIndex("left_pad"));
  const Eigen::Isometry3d X_HR =
      model_->RelativePose(q, model_->LinkIndex("hand"), model_->LinkIndex("right_pad"));
  // pad centres sit half a pad thickness (2 mm) out of the fingers' inner faces
  EXPECT_NEAR(X_HL.translation().y(), 0.03 + 0.002, 1e-12);
  EXPECT_NEAR(X_HR.translation().y(), -0.03 - 0.002, 1e-12);
}

TEST_F(DefaultRobotTest, MassIsThatOfALightweightArmOnATorso) {
  // 25 kg base + 19.5 kg torso + 1.5 kg arm base + 13 kg arm + 0.77 kg gripper + 1.7 kg head
  EXPECT_NEAR(model_->total_mass(), 61.47, 1e-9);
  for (int i = 0; i < model_->num_positions(); ++i) {
    EXPECT_GT(model_->velocity_limits()[i], 0.0);
    EXPECT_GT(model_->effort_limits()[i], 0.0);
    EXPECT_LT(model_->lower_limits()[i], model_->upper_limits()[i]);
  }
}

TEST(IiwaTest, ZeroConfigurationStandsStraightUp) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kIiwa);
  ASSERT_EQ(model.num_positions(), 7);
  const Eigen::Isometry3d X_B7 =
      model.FramePose(Eigen::VectorXd::Zero(7), model.LinkIndex("lbr_iiwa_link_7"));
  // the joint offsets add up along z: 0.1575 + 0.2025 + 0.2045 + 0.2155 + 0.1845 + 0.2155 + 0.081
  EXPECT_TRUE(X_B7.translation().isApprox(Eigen::Vector3d(0, 0, 1.261), 1e-9))
      << X_B7.translation().transpose();
  EXPECT_TRUE(X_B7.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
}

TEST(IiwaTest, RandomConfigurationsMatchTheUrdfOriginsComposedByHand) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kIiwa);
  RandomStream random(12);
  const int link7 = model.LinkIndex("lbr_iiwa_link_7");
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(model, random);
    const Eigen::Isometry3d X = model.FramePose(q, link7);
    const Eigen::Isometry3d expected = IiwaLink7ByHand(q);
    EXPECT_LT((X.translation() - expected.translation()).norm(), 1e-9);
    EXPECT_LT(RotationDistance(X.linear(), expected.linear()), 1e-8);
  }
}

// Central differences: truncation error ~h^2 |q'''| ~ 1e-12 and round-off ~1e-16 / h ~ 1e-10,
// far below the 1e-6 required.
void ExpectJacobianMatchesFiniteDifferences(const KinematicModel& model, int frame_a, int frame_f,
                                            std::uint64_t seed) {
  RandomStream random(seed);
  constexpr double kH = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(model, random);
    const Jacobian J = model.RelativeJacobian(q, frame_a, frame_f);
    for (int i = 0; i < model.num_positions(); ++i) {
      Eigen::VectorXd plus = q, minus = q;
      plus[i] += kH;
      minus[i] -= kH;
      const Eigen::Isometry3d X_plus = model.RelativePose(plus, frame_a, frame_f);
      const Eigen::Isometry3d X_minus = model.RelativePose(minus, frame_a, frame_f);
      const Eigen::AngleAxisd dR(X_plus.linear() * X_minus.linear().transpose());
      const Eigen::Vector3d w = dR.angle() * dR.axis() / (2 * kH);
      const Eigen::Vector3d v = (X_plus.translation() - X_minus.translation()) / (2 * kH);
      EXPECT_LT((J.block<3, 1>(0, i) - w).norm(), 1e-6) << "joint " << i;
      EXPECT_LT((J.block<3, 1>(3, i) - v).norm(), 1e-6) << "joint " << i;
    }
  }
}

TEST_F(DefaultRobotTest, JacobianMatchesFiniteDifferences) {
  const int base = 0;
  ExpectJacobianMatchesFiniteDifferences(*model_, base, model_->LinkIndex("tcp"), 21);
  ExpectJacobianMatchesFiniteDifferences(*model_, base, model_->LinkIndex("head_left"), 22);
  ExpectJacobianMatchesFiniteDifferences(*model_, base, model_->LinkIndex("left_pad"), 23);
  // relative: the palm camera seen from the head camera (both branches move)
  ExpectJacobianMatchesFiniteDifferences(*model_, model_->LinkIndex("head_left"),
                                         model_->LinkIndex("palm"), 24);
}

TEST(IiwaTest, JacobianMatchesFiniteDifferences) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kIiwa);
  ExpectJacobianMatchesFiniteDifferences(model, 0, model.LinkIndex("lbr_iiwa_link_7"), 31);
  ExpectJacobianMatchesFiniteDifferences(model, model.LinkIndex("lbr_iiwa_link_2"),
                                         model.LinkIndex("lbr_iiwa_link_7"), 32);
}

// A two-link arm whose second joint follows the first through a URDF <mimic> (multiplier -0.5,
// offset 0.1 rad), as coupled grippers do.
TEST(MimicJointTest, FollowsItsLeaderInKinematicsAndJacobian) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "kitchensim_arm_mimic.urdf";
  const std::string link_body =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" "
      "iyz=\"0\" izz=\"0.01\"/></inertial>";
  std::ofstream(file) << "<robot name=\"coupled\">\n"
                      << "  <link name=\"base\"/>\n"
                      << "  <link name=\"a\">" << link_body << "</link>\n"
                      << "  <link name=\"b\">" << link_body << "</link>\n"
                      << "  <link name=\"tip\"/>\n"
                      << "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/>"
                         "<child link=\"a\"/><axis xyz=\"0 0 1\"/>"
                         "<limit lower=\"-2\" upper=\"2\" velocity=\"1\" effort=\"1\"/></joint>\n"
                      << "  <joint name=\"j2\" type=\"revolute\"><parent link=\"a\"/>"
                         "<child link=\"b\"/><origin xyz=\"0.5 0 0\"/><axis xyz=\"0 0 1\"/>"
                         "<limit lower=\"-2\" upper=\"2\" velocity=\"1\" effort=\"1\"/>"
                         "<mimic joint=\"j1\" multiplier=\"-0.5\" offset=\"0.1\"/></joint>\n"
                      << "  <joint name=\"weld\" type=\"fixed\"><parent link=\"b\"/>"
                         "<child link=\"tip\"/><origin xyz=\"0.3 0 0\"/></joint>\n"
                      << "</robot>\n";
  const KinematicModel model = KinematicModel::FromUrdfFile(file);
  ASSERT_EQ(model.num_positions(), 1);
  EXPECT_EQ(model.position_names(), std::vector<std::string>{"j1"});
  const int tip = model.LinkIndex("tip");
  EXPECT_EQ(model.Chain(0, tip).position_indices, std::vector<int>{0});
  // planar two-link arm: tip = 0.5 (cos q, sin q) + 0.3 (cos(q + q2), sin(q + q2)), q2 = 0.1 - q/2
  for (double q1 : {-1.0, 0.0, 0.7}) {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, q1);
    const double q12 = q1 + 0.1 - 0.5 * q1;
    const Eigen::Vector3d expected(0.5 * std::cos(q1) + 0.3 * std::cos(q12),
                                   0.5 * std::sin(q1) + 0.3 * std::sin(q12), 0.0);
    EXPECT_TRUE(model.FramePose(q, tip).translation().isApprox(expected, 1e-12));
  }
  ExpectJacobianMatchesFiniteDifferences(model, 0, tip, 33);
}

TEST(PoseErrorTest, IsTheRotationVectorAndTheOffset) {
  const Eigen::Isometry3d X_AE = Origin(0.1, 0.2, 0.3, 0.1, -0.2, 0.3);
  const Eigen::Isometry3d X_AD = Rotation(Eigen::Vector3d::UnitY(), 0.25) * X_AE;
  const Vector6d e = PoseError(X_AE, X_AD);
  EXPECT_TRUE(e.head<3>().isApprox(Eigen::Vector3d(0, 0.25, 0), 1e-12));
  EXPECT_TRUE(e.tail<3>().isApprox(X_AD.translation() - X_AE.translation(), 1e-12));
}

}  // namespace
}  // namespace kitchensim::control
