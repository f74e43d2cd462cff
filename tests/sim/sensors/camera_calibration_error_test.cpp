#include "sim/sensors/camera_calibration_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "perception/vision/object_appearance.h"
#include "perception/vision/stereo_localizer.h"
#include "sim/render/camera_config.h"
#include "sim/render/camera_sensor.h"
#include "tests/sim/render/render_test_scenes.h"

namespace kitchensim::sim {
namespace {

using testing::LoadInline;
using testing::PosedRenderer;

// A head link 0.8 m from a green soda can on a counter, pitched down at it, with a stereo pair
// 0.1 m apart on it (optical frames: z along the view, x to the right, y down), under a lamp.
constexpr const char* kHead = R"(
nodes:
  - name: counter_top
    pose: {xyz: [0.95, 0, 0.88]}
    shape: {box: [0.62, 2.42, 0.04]}
    look: {rgb: [0.32, 0.3, 0.3]}
  - name: lamp
    pose: {xyz: [0.3, 0.0, 2.0]}
    light: {type: point, intensity: 1.5}
  - name: green_can
    pose: {xyz: [0.75, 0.0, 0.961]}
    shape: {cylinder: {radius: 0.033, length: 0.122}}
    look: {rgb: [0.1, 0.6, 0.2]}
  - name: head_link
    pose: {xyz: [0.1, 0.0, 1.35], rpy: [0, 0.55, 0]}
    children:
      - name: head_left
        pose: {xyz: [0.085, 0.05, 0.04], rpy: [-1.5707963267948966, 0, -1.5707963267948966]}
      - name: head_right
        pose: {xyz: [0.085, -0.05, 0.04], rpy: [-1.5707963267948966, 0, -1.5707963267948966]}
)";

double AngleRad(const Eigen::Isometry3d& X) { return Eigen::AngleAxisd(X.linear()).angle(); }

TEST(CameraCalibrationErrorTest, AnExactCalibrationHasNoError) {
  const Scene scene = LoadInline(kHead);
  const Eigen::Isometry3d X_CA = DrawCalibrationError(scene, *scene.Find("head_left"), {}, 7);
  EXPECT_TRUE(X_CA.isApprox(Eigen::Isometry3d::Identity(), 0.0));
}

TEST(CameraCalibrationErrorTest, ThePairOnOneLinkKeepsItsCalibrationToEachOther) {
  const Scene scene = LoadInline(kHead);
  const std::vector<Eigen::Isometry3d> X_W = scene.initial_world_poses();
  const int left = *scene.Find("head_left"), right = *scene.Find("head_right");
  const Eigen::Isometry3d X_WL = X_W[left], X_WR = X_W[right];
  const Eigen::Isometry3d X_LA = DrawCalibrationError(scene, left, {0.5, 0.0}, 7);
  const Eigen::Isometry3d X_RA = DrawCalibrationError(scene, right, {0.5, 0.0}, 7);
  // off against the head: a rotation of 0.5 deg per axis is about 0.87 deg
  EXPECT_GT(AngleRad(X_LA), 0.1 * std::numbers::pi / 180.0);
  // the actual pair is the calibrated pair, moved rigidly: its relative pose is unchanged
  const Eigen::Isometry3d relative_calibrated = X_WL.inverse() * X_WR;
  const Eigen::Isometry3d relative_actual = (X_WL * X_LA).inverse() * (X_WR * X_RA);
  EXPECT_TRUE(relative_actual.isApprox(relative_calibrated, 1e-12));
  // ... by one rotation about the head link's origin, which does not move
  const Eigen::Isometry3d X_WP = X_W[*scene.Find("head_link")];
  const Eigen::Isometry3d R_left = X_WP.inverse() * X_WL * X_LA * (X_WP.inverse() * X_WL).inverse();
  const Eigen::Isometry3d R_right =
      X_WP.inverse() * X_WR * X_RA * (X_WP.inverse() * X_WR).inverse();
  EXPECT_TRUE(R_left.isApprox(R_right, 1e-12));
  EXPECT_LT(R_left.translation().norm(), 1e-12);
}

// The rotation vector of a rotation [rad].
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Over 800 episodes, each part's rotation vector per axis has mean 0 and the stated sigma: the
// mean within 4 standard errors (sigma / sqrt(800)), the rms within 4 of its relative standard
// error 1 / sqrt(2 n) = 2.5 %.
TEST(CameraCalibrationErrorTest, EachPartHasTheStatedAccuracyPerAxis) {
  const Scene scene = LoadInline(kHead);
  const int mount = *scene.Find("head_left");
  const Eigen::Isometry3d X_PC = scene.nodes()[mount].X_PN;
  constexpr int kSeeds = 800;
  for (const bool rig : {true, false}) {
    const double sigma_deg = rig ? 0.2 : 0.03, sigma_rad = sigma_deg * std::numbers::pi / 180.0;
    const CalibrationAccuracy accuracy =
        rig ? CalibrationAccuracy{sigma_deg, 0.0} : CalibrationAccuracy{0.0, sigma_deg};
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const Eigen::Isometry3d X_CA = DrawCalibrationError(scene, mount, accuracy, seed);
      // the rig's about the link's origin (in P), the camera's about its optical centre (in C)
      const Eigen::Isometry3d R = rig ? X_PC * X_CA * X_PC.inverse() : X_CA;
      EXPECT_LT(R.translation().norm(), 1e-12);
      const Eigen::Vector3d v = RotationVector(R.linear());
      sum += v;
      sum2 += v.cwiseProduct(v);
    }
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LT(std::abs(sum[axis] / kSeeds), 4.0 * sigma_rad / std::sqrt(kSeeds)) << axis;
      EXPECT_NEAR(std::sqrt(sum2[axis] / kSeeds) / sigma_rad, 1.0, 0.10) << rig << axis;
    }
  }
}

TEST(CameraCalibrationErrorTest, ThePartsAreDrawnApartAndPerEpisode) {
  const Scene scene = LoadInline(kHead);
  const int left = *scene.Find("head_left"), right = *scene.Find("head_right");
  const Eigen::Isometry3d both = DrawCalibrationError(scene, left, {0.2, 0.03}, 1);
  // the rig's rotation does not depend on whether the camera has one of its own
  EXPECT_TRUE(both.isApprox(DrawCalibrationError(scene, left, {0.2, 0.0}, 1) *
                                DrawCalibrationError(scene, left, {0.0, 0.03}, 1),
                            1e-12));
  // each camera its own rotation; another episode, another error; the same, the same
  EXPECT_FALSE(DrawCalibrationError(scene, left, {0.0, 0.03}, 1)
                   .isApprox(DrawCalibrationError(scene, right, {0.0, 0.03}, 1)));
  EXPECT_FALSE(both.isApprox(DrawCalibrationError(scene, left, {0.2, 0.03}, 2)));
  EXPECT_TRUE(both.isApprox(DrawCalibrationError(scene, left, {0.2, 0.03}, 1), 0.0));
}

// What a calibration error does to a measurement: the pair sees the can from its actual poses,
// perception converts with the calibrated ones, so the can appears turned about the head link's
// origin by the inverse rotation, p_W' = X_WP R^-1 X_WP^-1 p_W: at 0.8 m, 14 mm per degree.
TEST(CameraCalibrationErrorTest, TheStereoEstimateTurnsWithTheErrorAboutTheHead) {
  const Scene scene = LoadInline(kHead);
  const std::vector<Eigen::Isometry3d> X_W = scene.initial_world_poses();
  const int left = *scene.Find("head_left"), right = *scene.Find("head_right");
  const auto renderer = PosedRenderer(scene);
  const perception::ObjectCatalogue catalogue = perception::ObjectCatalogue::Load(
      std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets/perception/objects.yaml");
  const perception::ColourRange& green = catalogue.Find("green_can").colour;
  // the can's estimate in the world, with the rig calibrated to sigma_deg (seed 5's error)
  auto estimate = [&](double sigma_deg, Eigen::Isometry3d* X_WA_left) {
    CameraSpec specs[2] = {DefaultCameraSpec("head_left"), DefaultCameraSpec("head_right")};
    CameraSensor cameras[2] = {
        CameraSensor(specs[0], 5, DrawCalibrationError(scene, left, {sigma_deg, 0.0}, 5)),
        CameraSensor(specs[1], 5, DrawCalibrationError(scene, right, {sigma_deg, 0.0}, 5))};
    const SensorFaults none;
    cv::Mat images[2];
    for (int i = 0; i < 2; ++i) {
      cameras[i].Capture(*renderer, X_W[i == 0 ? left : right], 1.0, none);
      const std::vector<CameraFrame> frames = cameras[i].Deliver(0.0, none);
      images[i] = frames.at(0).bgr;
      if (i == 0) *X_WA_left = frames.at(0).X_WA;
    }
    const perception::StereoLocalizer localizer(
        MakeStereoModel(specs[0].model, specs[1].model, X_W[left], X_W[right]));
    const perception::VisualEstimate e = localizer.Locate(images[0], images[1], green);
    EXPECT_TRUE(e.detected) << sigma_deg;
    return Eigen::Vector3d(X_W[left] * e.p_CO);
  };
  Eigen::Isometry3d X_WA_exact, X_WA_off;
  const Eigen::Vector3d p_exact = estimate(0.0, &X_WA_exact);
  const Eigen::Vector3d p_off = estimate(1.0, &X_WA_off);
  EXPECT_TRUE(X_WA_exact.isApprox(X_W[left], 1e-15));
  // the rotation R about the head link's origin, in the world: X_WA = R_W X_WC about p_WP
  const Eigen::Isometry3d X_WP = X_W[*scene.Find("head_link")];
  const Eigen::Isometry3d R_W = X_WA_off * X_W[left].inverse();
  const Eigen::Vector3d predicted = R_W.inverse() * p_exact;
  const double shift_m = (predicted - p_exact).norm();
  ASSERT_GT(shift_m, 0.005) << "seed 5's 1-deg error should move the can by centimetres";
  EXPECT_LT((R_W.inverse() * X_WP.translation() - X_WP.translation()).norm(), 1e-12);
  // the estimate follows within a tenth of the shift: a moved blob falls on other pixels and
  // noise, the triangulation's own error at 0.8 m is a fraction of a millimetre
  EXPECT_LT((p_off - predicted).norm(), 0.1 * shift_m)
      << "exact " << p_exact.transpose() << " off " << p_off.transpose() << " predicted "
      << predicted.transpose();
}

}  // namespace
}  // namespace kitchensim::sim
