#include "sim/render/camera_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/render/camera_config.h"
#include "tests/sim/render/render_test_scenes.h"

namespace kitchensim::sim {
namespace {

using testing::CameraLookingAlongX;
using testing::LoadInline;
using testing::PosedRenderer;

constexpr const char* kWall = R"(
nodes:
  - name: wall
    pose: {xyz: [2.05, 0, 0]}
    shape: {box: [0.1, 6, 6]}
  - name: lamp
    pose: {xyz: [0.5, 0, 1.0]}
    light: {type: point}
)";

// A tiny camera: these tests are about timing and faults, not pixels.
CameraSpec TinyCamera(const std::string& name) {
  CameraSpec spec = DefaultCameraSpec(name);
  spec.model = PinholeFromFov(16, 12, 60.0);
  spec.rate_hz = 10.0;
  return spec;
}

// Captures every frame due up to t_end and returns how many were queued.
int CaptureUntil(CameraSensor& camera, const Renderer& renderer, const SensorFaults& faults,
                 double t_end) {
  int queued = 0;
  while (camera.IsDue(t_end)) {
    queued += camera.Capture(renderer, CameraLookingAlongX({0, 0, 0}), 1.0, faults) ? 1 : 0;
  }
  return queued;
}

TEST(CameraSensorTest, CameraSwitchedOffYieldsNoFrames) {
  const Scene scene = LoadInline(kWall);
  const auto renderer = PosedRenderer(scene);
  SensorFaults faults(1);
  faults.AddOff("palm", {0.0, 100.0});
  CameraSensor camera(TinyCamera("palm"), 1);
  EXPECT_EQ(CaptureUntil(camera, *renderer, faults, 5.0), 0);
  EXPECT_TRUE(camera.Deliver(10.0, faults).empty());
  EXPECT_EQ(camera.frames_lost_link(), camera.frames_attempted());
  EXPECT_EQ(camera.frames_attempted(), 51u);  // t = 0, 0.1, ..., 5.0
}

TEST(CameraSensorTest, LinkDownIntervalLosesExactlyItsFrames) {
  const Scene scene = LoadInline(kWall);
  const auto renderer = PosedRenderer(scene);
  SensorFaults faults(1);
  faults.AddOff("palm", {1.0, 2.0});  // frames 10 to 19 are taken while the link is down
  CameraSensor camera(TinyCamera("palm"), 1);
  CaptureUntil(camera, *renderer, faults, 2.95);
  const auto frames = camera.Deliver(3.0, faults);
  ASSERT_EQ(frames.size(), 20u);
  for (const CameraFrame& f : frames) EXPECT_TRUE(f.index < 10 || f.index >= 20) << f.index;
}

TEST(CameraSensorTest, DroppedFractionWithinThreeSigmaOfProbability) {
  const Scene scene = LoadInline(kWall);
  const auto renderer = PosedRenderer(scene);
  for (const double p : {0.1, 0.3, 0.5}) {
    SensorFaults faults(42);
    faults.AddDrop("head_left", {p, {0.0, 1e6}});
    CameraSensor camera(TinyCamera("head_left"), 42);
    const int n = 2000;
    const int queued = CaptureUntil(camera, *renderer, faults, (n - 1) / 10.0);
    ASSERT_EQ(camera.frames_attempted(), static_cast<std::uint64_t>(n));
    const double dropped = 1.0 - static_cast<double>(queued) / n;
    // binomial: sigma = sqrt(p (1 - p) / n)
    EXPECT_NEAR(dropped, p, 3.0 * std::sqrt(p * (1 - p) / n)) << p;
    EXPECT_EQ(camera.frames_dropped(), static_cast<std::uint64_t>(n - queued));
  }
}

TEST(CameraSensorTest, FrameTakenAtTIsDeliveredAtTPlusLatency) {
  const Scene scene = LoadInline(kWall);
  const auto renderer = PosedRenderer(scene);
  CameraSpec spec = TinyCamera("head_right");
  spec.latency_s = 0.25;
  CameraSensor camera(spec, 3);
  const SensorFaults faults(3);
  CaptureUntil(camera, *renderer, faults, 0.0);  // frame 0 at t = 0
  EXPECT_TRUE(camera.Deliver(0.2499, faults).empty());
  const auto frames = camera.Deliver(0.25, faults);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_DOUBLE_EQ(frames[0].time_s, 0.0);
  EXPECT_DOUBLE_EQ(frames[0].delivery_time_s, 0.25);
  EXPECT_EQ(frames[0].bgr.size(), cv::Size(16, 12));
}

TEST(CameraSensorTest, SameSeedGivesIdenticalImagesOtherSeedsDiffer) {
  const Scene scene = LoadInline(kWall);
  const auto renderer = PosedRenderer(scene);
  CameraSpec spec = DefaultCameraSpec("head_left");
  spec.model = PinholeFromFov(64, 48, 60.0);
  auto first_frame = [&](std::uint64_t seed) {
    CameraSensor camera(spec, seed);
    const SensorFaults faults(seed);
    camera.Capture(*renderer, CameraLookingAlongX({0, 0, 0}), 1.0, faults);
    return camera.Deliver(1.0, faults).at(0).bgr;
  };
  const cv::Mat a = first_frame(5), b = first_frame(5), c = first_frame(6);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
}

TEST(CameraSensorTest, NoiseHasTheModelledVariance) {
  // a uniform radiance: the spread of the pixels is sqrt(shot * signal + read^2)
  CameraSpec spec = DefaultCameraSpec("head_left");
  spec.exposure = 1.0;
  spec.read_noise = 2.0;
  spec.shot_noise = 0.5;
  const cv::Mat radiance(200, 200, CV_32FC3, cv::Scalar(0.4, 0.4, 0.4));
  const cv::Mat bgr = ExposeImage(radiance, spec, 11);
  cv::Scalar mean, stddev;
  cv::meanStdDev(bgr.reshape(1), mean, stddev);
  const double signal = 255 * 0.4;
  const double sigma = std::sqrt(0.5 * signal + 4.0);
  // 120000 samples: the sample mean and spread are within 1% of sigma; rounding adds 1/12 DN^2
  EXPECT_NEAR(mean[0], signal, 0.1);
  EXPECT_NEAR(stddev[0], std::sqrt(sigma * sigma + 1.0 / 12.0), 0.05 * sigma);
}

}  // namespace
}  // namespace kitchensim::sim
