#include "sim/render/camera_config.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/scene/scene_loader.h"
#include "tests/sim/render/render_test_scenes.h"

namespace kitchensim::sim {
namespace {

using testing::LoadInline;

const std::filesystem::path kAssets = std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets";

constexpr const char* kMounts = R"(
nodes:
  - name: head_left
    pose: {xyz: [0, 0.05, 1.5]}
  - name: head_right
    pose: {xyz: [0, -0.05, 1.5]}
  - name: other
)";

// The kitchen robot's cameras come from its sensors file, beside its URDF.
TEST(CameraConfigTest, TheRobotsCamerasComeFromItsSensorsFile) {
  MeshCache meshes;
  const Scene scene = LoadScene(kAssets / "scenes/kitchen.yaml", meshes);
  const auto specs = ReadCameraSpecs(nullptr, scene);
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_EQ(specs[0].name, "head_left");
  EXPECT_EQ(specs[0].model.width_px, 640);
  EXPECT_EQ(specs[0].model.height_px, 480);
  EXPECT_DOUBLE_EQ(specs[0].rate_hz, 15.0);
  // 60 deg horizontal: fx = 320 / tan(30 deg)
  EXPECT_NEAR(specs[0].model.fx(), 320.0 / std::tan(M_PI / 6), 1e-9);
  const CameraSpec& palm = specs[2];
  EXPECT_EQ(palm.name, "palm");
  EXPECT_EQ(palm.model.width_px, 320);
  EXPECT_DOUBLE_EQ(palm.rate_hz, 30.0);
  EXPECT_NEAR(palm.model.fx(), 160.0, 1e-9);  // 90 deg: fx = 160 / tan(45 deg)
  EXPECT_DOUBLE_EQ(palm.model.dist[0], -0.08);
  const std::vector<StereoPair> pairs = ReadStereoPairs(nullptr, scene, specs);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(StereoPartner(pairs, "head_right")->partner, "head_left");
  EXPECT_FALSE(StereoPartner(pairs, "head_right")->left);
  EXPECT_FALSE(StereoPartner(pairs, "palm"));
}

// Without a robot's sensors file a scene has no cameras until a scenario mounts them.
TEST(CameraConfigTest, ScenarioOverridesDefaults) {
  const Scene scene = LoadInline(kMounts);
  EXPECT_TRUE(ReadCameraSpecs(nullptr, scene).empty());
  const YamlNode cameras = YamlNode::LoadString(R"(
head_left: {width_px: 320, height_px: 240, rate_hz: 5, distortion: [0.1, 0, 0, 0, 0],
            latency_s: 0.05, good_range_m: [0.5, 1.0], calibration_error_deg: {camera: 0.02}}
extra: {mount: other, fx: 300, cx: 100, cy: 80, width_px: 200, height_px: 160}
)",
                                                "scenario.yaml");
  const auto specs = ReadCameraSpecs(&cameras, scene);
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].name, "extra");
  EXPECT_EQ(specs[0].mount, "other");
  EXPECT_DOUBLE_EQ(specs[0].model.fy(), 300.0);
  EXPECT_DOUBLE_EQ(specs[0].model.cx(), 100.0);
  EXPECT_EQ(specs[1].model.width_px, 320);
  // the field of view is kept when only the size changes
  EXPECT_NEAR(specs[1].model.fx(), 160.0 / std::tan(M_PI / 6), 1e-9);
  EXPECT_DOUBLE_EQ(specs[1].model.dist[0], 0.1);
  EXPECT_DOUBLE_EQ(specs[1].latency_s, 0.05);
  EXPECT_DOUBLE_EQ(specs[1].good_range_far_m, 1.0);
  // a calibration accuracy not given is exact
  EXPECT_DOUBLE_EQ(specs[1].calibration.camera_deg, 0.02);
  EXPECT_DOUBLE_EQ(specs[1].calibration.rig_deg, 0.0);
  EXPECT_DOUBLE_EQ(specs[0].calibration.camera_deg, 0.0);
  // a pair of cameras the scenario knows, each in one pair
  const YamlNode bad = YamlNode::LoadString("[[head_left, extra], [extra, head_left]]", "s.yaml");
  try {
    ReadStereoPairs(&bad, scene, specs);
    ADD_FAILURE() << "a camera in two pairs was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in a stereo pair already"), std::string::npos);
  }
}

TEST(CameraConfigTest, BadEntriesNameFileLineAndKey) {
  const Scene scene = LoadInline(kMounts);
  for (const char* text :
       {"head_left: {widht_px: 3}", "cam: {mount: nowhere}", "head_left: {fov_deg: 50, fx: 300}",
        "head_left: {distortion: [1, 2]}", "head_left: {good_range_m: [2, 1]}",
        "head_left: {rate_hz: -1}", "head_left: {calibration_error_deg: 0.2}",
        "head_left: {calibration_error_deg: {rig: -0.1}}",
        "head_left: {calibration_error_deg: {hand_eye: 0.1}}"}) {
    const YamlNode cameras = YamlNode::LoadString(text, "scenario.yaml");
    try {
      ReadCameraSpecs(&cameras, scene);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "scenario.yaml") << text;
      EXPECT_EQ(e.line(), 1) << text;
    }
  }
}

TEST(CameraConfigTest, StereoModelFromMountsHasOpenCvRAndT) {
  const Scene scene = LoadInline(kMounts);
  // optical frames: both cameras look along world +x, the right one 0.1 m to the right
  const Eigen::Isometry3d X_WL = testing::CameraLookingAlongX({0, 0.05, 1.5});
  const Eigen::Isometry3d X_WR = testing::CameraLookingAlongX({0, -0.05, 1.5});
  const auto m = MakeStereoModel(DefaultCameraSpec("head_left").model,
                                 DefaultCameraSpec("head_right").model, X_WL, X_WR);
  EXPECT_NEAR(m.T[0], -0.1, 1e-12);
  EXPECT_NEAR(m.T[1], 0.0, 1e-12);
  EXPECT_NEAR(m.T[2], 0.0, 1e-12);
  EXPECT_NEAR(cv::norm(m.R - cv::Matx33d::eye()), 0.0, 1e-12);
  EXPECT_NEAR(m.Baseline(), 0.1, 1e-12);
}

}  // namespace
}  // namespace kitchensim::sim
