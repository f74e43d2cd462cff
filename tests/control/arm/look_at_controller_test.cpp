#include "control/arm/look_at_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/random.h"

namespace kitchensim::control {
namespace {

const std::string kDefaultRobot =
    std::string(KITCHENSIM_SOURCE_DIR) + "/assets/robots/kitchen_robot.urdf";
constexpr double kDeg = std::numbers::pi / 180.0;

// The angle between the camera's +z at q and the ray to p_BT, from forward kinematics alone.
double AngleToTarget(const KinematicModel& model, int camera, const Eigen::VectorXd& q,
                     const Eigen::Vector3d& p_BT) {
  const Eigen::Isometry3d X_BC = model.FramePose(q, camera);
  const Eigen::Vector3d d = (p_BT - X_BC.translation()).normalized();
  return std::acos(std::clamp(X_BC.linear().col(2).dot(d), -1.0, 1.0));
}

// Targets 0.5 to 3 m from the head, up to 130 degrees to the side and from 55 degrees below to
// 20 degrees above the horizon: inside the head's pan (+-160) and tilt (-35..70) ranges with
// margin for the cameras' offset from the axes. The issue asks for 0.5 degrees.
TEST(LookAtControllerTest, PointsEitherStereoCameraAtRandomTargets) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kDefaultRobot);
  const Eigen::Vector3d p_head(0.0, 0.0, 1.30);
  RandomStream random(51);
  for (const char* camera_name : {"head_left", "head_right"}) {
    const int camera = model.LinkIndex(camera_name);
    const LookAtController look(model, camera);
    EXPECT_EQ(look.chain().position_indices, (std::vector<int>{8, 9}));
    double worst = 0.0;
    for (int trial = 0; trial < 100; ++trial) {
      const double azimuth = random.Uniform(-130, 130) * kDeg;
      const double elevation = random.Uniform(-55, 20) * kDeg;
      const double range = random.Uniform(0.5, 3.0);
      const Eigen::Vector3d p_BT =
          p_head + range * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                           std::cos(elevation) * std::sin(azimuth),
                                           std::sin(elevation));
      const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.num_positions());
      const LookAtResult result = look.PointAt(q0, p_BT);
      const double angle = AngleToTarget(model, camera, result.q, p_BT);
      worst = std::max(worst, angle);
      EXPECT_TRUE(result.converged) << camera_name << " trial " << trial;
      EXPECT_LT(angle, 0.5 * kDeg) << camera_name << " trial " << trial;
      EXPECT_TRUE(model.IsWithinLimits(result.q));
      // only the head moved
      EXPECT_EQ(result.q.head<8>(), q0.head<8>());
    }
    std::cout << camera_name << ": worst pointing error " << worst / kDeg << " deg\n";
  }
}

TEST(LookAtControllerTest, PointsAlongADirection) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kDefaultRobot);
  const int camera = model.LinkIndex("head_left");
  const LookAtController look(model, camera);
  const Eigen::Vector3d direction(1.0, 0.5, -0.8);
  const LookAtResult result =
      look.PointAlong(Eigen::VectorXd::Zero(model.num_positions()), direction);
  ASSERT_TRUE(result.converged);
  const Eigen::Vector3d z = model.FramePose(result.q, camera).linear().col(2);
  EXPECT_LT(std::acos(std::clamp(z.dot(direction.normalized()), -1.0, 1.0)), 0.5 * kDeg);
}

TEST(LookAtControllerTest, TargetBehindThePanLimitIsNotConverged) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kDefaultRobot);
  const int camera = model.LinkIndex("head_left");
  const LookAtController look(model, camera);
  // straight behind: pan would need 180 degrees, the head turns 160
  const LookAtResult result =
      look.PointAt(Eigen::VectorXd::Zero(model.num_positions()), Eigen::Vector3d(-2.0, 0.0, 1.3));
  EXPECT_FALSE(result.converged);
  EXPECT_TRUE(model.IsWithinLimits(result.q));
  // the best view within the limits: about 20 degrees short
  EXPECT_NEAR(result.angle_error, 20 * kDeg, 3 * kDeg);
}

TEST(LookAtControllerTest, RateMovesTowardTheGoalWithinVelocityLimits) {
  const KinematicModel model = KinematicModel::FromUrdfFile(kDefaultRobot);
  const LookAtController look(model, model.LinkIndex("head_left"));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_positions());
  const LookAtResult goal = look.PointAt(q, Eigen::Vector3d(0.3, -1.5, 0.9));
  ASSERT_TRUE(goal.converged);
  for (int tick = 0; tick < 300; ++tick) {
    const Eigen::VectorXd qdot = look.Rate(q, goal.q);
    ASSERT_TRUE((qdot.cwiseAbs().array() <= model.velocity_limits().array() + 1e-12).all());
    q += 0.01 * qdot;
  }
  EXPECT_LT((q - goal.q).norm(), 1e-4);
}

}  // namespace
}  // namespace kitchensim::control
