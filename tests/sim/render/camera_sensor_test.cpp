#include "sim/render/camera_sensor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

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

// Bitwise equality of two images of any type (NaN-free: 0 only when every byte agrees).
bool BitIdentical(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int v = 0; v < a.rows; ++v) {
    if (std::memcmp(a.ptr(v), b.ptr(v), a.cols * a.elemSize()) != 0) return false;
  }
  return true;
}

// A real scene: the default kitchen with its lamps, the props on the counter, its own meshes.
const Scene& Kitchen() {
  static MeshCache meshes;
  static const Scene scene = LoadScene(
      std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml", meshes);
  return scene;
}

// The head's view of the counter: 1.3 m up, looking along +x, 30 deg down.
Eigen::Isometry3d HeadView() {
  Eigen::Isometry3d X_WC = CameraLookingAlongX({0, 0, 1.3});
  X_WC.linear() =
      Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).matrix() * X_WC.linear();
  return X_WC;
}

TEST(CameraSensorTest, WindowPixelsEqualTheFullFramesBitForBit) {
  // the head camera (pinhole) and the palm camera (barrel distortion) of the default scenario,
  // windows on and off the 4x4 packet grid, at the image's edges and corners and one pixel wide
  const auto renderer = PosedRenderer(Kitchen());
  for (const std::string name : {"head_left", "palm"}) {
    const CameraSpec spec = DefaultCameraSpec(name);
    const int w = spec.model.width_px, h = spec.model.height_px;
    const SensorFaults faults(7);
    CameraSensor full_camera(spec, 7);
    full_camera.Capture(*renderer, HeadView(), 0.9, faults);
    const CameraFrame full = full_camera.Deliver(1.0, faults).at(0);
    ASSERT_EQ(full.window, cv::Rect(0, 0, w, h));
    EXPECT_EQ(full_camera.rays_cast(), static_cast<long>(w) * h);
    // the frame shows the counter and its props: a window over it tests shading and shadows
    const int hits = cv::countNonZero(full.ids >= 0);
    EXPECT_GT(hits, w * h / 2) << name;
    // a shadow ray per lit hit and light that it faces: the kitchen's lamp and window light
    int lights = 0;
    for (const SceneNode& n : Kitchen().nodes()) lights += n.light.has_value();
    ASSERT_EQ(lights, 2);
    EXPECT_GT(full_camera.shadow_rays(), hits / 2) << name;
    EXPECT_LE(full_camera.shadow_rays(), static_cast<long>(lights) * hits) << name;
    for (const cv::Rect window :
         {cv::Rect(0, 0, w, h), cv::Rect(w / 2 - 37, h / 2 - 20, 75, 41), cv::Rect(1, 2, 3, 5),
          cv::Rect(w - 9, h - 6, 9, 6), cv::Rect(w / 3, 0, 1, h), cv::Rect(0, h / 4, w, 1),
          cv::Rect(w - 30, -10, 100, 30)}) {
      CameraSensor camera(spec, 7);
      camera.Capture(*renderer, HeadView(), 0.9, faults, FrameRequest::Window(window));
      const CameraFrame part = camera.Deliver(1.0, faults).at(0);
      const cv::Rect inside = window & cv::Rect(0, 0, w, h);  // a window is clipped to the image
      ASSERT_EQ(part.window, inside);
      EXPECT_TRUE(BitIdentical(part.bgr, full.bgr(inside))) << name << " " << window;
      EXPECT_TRUE(BitIdentical(part.depth_C, full.depth_C(inside))) << name << " " << window;
      EXPECT_TRUE(BitIdentical(part.ids, full.ids(inside))) << name << " " << window;
      // the packets that cover the window, no more: at most 3 pixels beyond each edge
      EXPECT_GE(camera.rays_cast(), inside.area());
      EXPECT_LE(camera.rays_cast(), (inside.width + 6) * (inside.height + 6));
    }
  }
}

TEST(CameraSensorTest, RenderedAgainOrDeferredFramesEqualTheFullFrameBitForBit) {
  // a window's fallback (the whole frame rendered again) and a deferred frame rendered later in
  // the same tick carry the full frame's pixels: the same pose, light and noise seed
  const auto renderer = PosedRenderer(Kitchen());
  const CameraSpec spec = DefaultCameraSpec("head_left");
  const cv::Rect image(0, 0, spec.model.width_px, spec.model.height_px);
  const SensorFaults faults(3);
  CameraSensor full_camera(spec, 3), window_camera(spec, 3), deferred_camera(spec, 3);
  full_camera.Capture(*renderer, HeadView(), 0.7, faults);
  window_camera.Capture(*renderer, HeadView(), 0.7, faults,
                        FrameRequest::Window(cv::Rect(40, 30, 50, 20)));
  deferred_camera.Capture(*renderer, HeadView(), 0.7, faults, FrameRequest::Deferred());
  const CameraFrame full = full_camera.Deliver(1.0, faults).at(0);
  CameraFrame again = window_camera.Deliver(1.0, faults).at(0);
  CameraFrame deferred = deferred_camera.Deliver(1.0, faults).at(0);
  EXPECT_FALSE(deferred.rendered);
  EXPECT_TRUE(deferred.deferred);
  EXPECT_TRUE(deferred.bgr.empty());
  EXPECT_EQ(deferred_camera.frames_skipped(), 0u);
  window_camera.RenderAgain(*renderer, &again, image);
  const cv::Rect band(0, 100, image.width, 17);
  deferred_camera.RenderAgain(*renderer, &deferred, band);
  EXPECT_TRUE(BitIdentical(again.bgr, full.bgr));
  EXPECT_TRUE(BitIdentical(again.ids, full.ids));
  ASSERT_TRUE(deferred.rendered);
  EXPECT_EQ(deferred.window, band);
  EXPECT_TRUE(BitIdentical(deferred.bgr, full.bgr(band)));
  EXPECT_EQ(window_camera.frames_rendered_again(), 1u);
}

TEST(CameraSensorTest, AFallbackRendersOnlyTheRestOfItsWindow) {
  // the window's own pixels are the full frame's already: the fallback casts the rest's rays
  const auto renderer = PosedRenderer(Kitchen());
  const CameraSpec spec = DefaultCameraSpec("head_left");
  const cv::Rect image(0, 0, spec.model.width_px, spec.model.height_px);
  const SensorFaults faults(3);
  CameraSensor full_camera(spec, 5);
  full_camera.Capture(*renderer, HeadView(), 0.8, faults);
  const CameraFrame full = full_camera.Deliver(1.0, faults).at(0);
  for (const cv::Rect window : {cv::Rect(100, 80, 320, 240), cv::Rect(0, 0, 200, 480),
                                cv::Rect(0, 470, 640, 10), cv::Rect(3, 5, 1, 1)}) {
    CameraSensor camera(spec, 5);
    camera.Capture(*renderer, HeadView(), 0.8, faults, FrameRequest::Window(window));
    CameraFrame frame = camera.Deliver(1.0, faults).at(0);
    const long window_rays = camera.rays_cast();
    camera.RenderAgain(*renderer, &frame, image);
    ASSERT_EQ(frame.window, image);
    EXPECT_TRUE(BitIdentical(frame.bgr, full.bgr)) << window;
    EXPECT_TRUE(BitIdentical(frame.depth_C, full.depth_C)) << window;
    EXPECT_TRUE(BitIdentical(frame.ids, full.ids)) << window;
    // the rest's pieces, each with at most a packet's 3 pixels beyond its edges
    const long rest_rays = camera.rays_cast() - window_rays;
    EXPECT_GE(rest_rays, image.area() - window.area()) << window;
    EXPECT_LE(rest_rays, image.area() - window.area() + 4 * 3 * (image.width + image.height))
        << window;
  }
}

// The sensor model written out as its separate steps, one plain scalar pass each over the
// window's rendered radiance (R, G, B): exposure, the counter-based normal draws, noise of the
// modelled variance, rounding to nearest (ties to even, the FPU's mode) and clipping to 8 bits,
// then the channel order B, G, R. Pixel (u, v) of the image draws counters 2 (v w + u) and
// 2 (v w + u) + 1: R from the first hash's low word, G from its high word, B from the second's
// low word (sim/render/sensor_model.h). The fused pass must give these bytes exactly.
cv::Mat ReferenceSensorModel(const cv::Mat& radiance_rgb, const CameraSpec& spec,
                             std::uint64_t seed, cv::Point origin, int image_width_px) {
  const float gain = static_cast<float>(255.0 * spec.exposure);
  const float shot = static_cast<float>(spec.shot_noise);
  const float read2 = static_cast<float>(spec.read_noise * spec.read_noise);
  cv::Mat signal(radiance_rgb.size(), CV_32FC3), z(radiance_rgb.size(), CV_32FC3);
  cv::Mat dn(radiance_rgb.size(), CV_32FC3), rgb(radiance_rgb.size(), CV_8UC3);
  cv::Mat bgr(radiance_rgb.size(), CV_8UC3);
  const auto each = [&](auto step) {
    for (int v = 0; v < radiance_rgb.rows; ++v) {
      for (int u = 0; u < radiance_rgb.cols; ++u) step(u, v);
    }
  };
  each([&](int u, int v) {  // exposure
    for (int c = 0; c < 3; ++c)
      signal.at<cv::Vec3f>(v, u)[c] = gain * radiance_rgb.at<cv::Vec3f>(v, u)[c];
  });
  each([&](int u, int v) {  // the pixel's normal draws, from its place in the full image
    const std::uint64_t counter =
        2 * (static_cast<std::uint64_t>(origin.y + v) * image_width_px + origin.x + u);
    const std::uint64_t h0 = sensor_noise::CounterHash(seed, counter);
    const std::uint64_t h1 = sensor_noise::CounterHash(seed, counter + 1);
    const std::uint32_t bits[3] = {static_cast<std::uint32_t>(h0),
                                   static_cast<std::uint32_t>(h0 >> 32),
                                   static_cast<std::uint32_t>(h1)};
    for (int c = 0; c < 3; ++c) z.at<cv::Vec3f>(v, u)[c] = sensor_noise::StandardNormal(bits[c]);
  });
  each([&](int u, int v) {  // shot and read noise
    for (int c = 0; c < 3; ++c) {
      const float s = signal.at<cv::Vec3f>(v, u)[c];
      dn.at<cv::Vec3f>(v, u)[c] =
          s + std::sqrt(std::max(s, 0.0f) * shot + read2) * z.at<cv::Vec3f>(v, u)[c];
    }
  });
  each([&](int u, int v) {  // quantisation
    for (int c = 0; c < 3; ++c) {
      const long q = std::lrint(dn.at<cv::Vec3f>(v, u)[c]);
      rgb.at<cv::Vec3b>(v, u)[c] = static_cast<uchar>(std::clamp(q, 0L, 255L));
    }
  });
  each([&](int u, int v) {  // OpenCV's channel order
    for (int c = 0; c < 3; ++c) bgr.at<cv::Vec3b>(v, u)[c] = rgb.at<cv::Vec3b>(v, u)[2 - c];
  });
  return bgr;
}

TEST(CameraSensorTest, FramesAreTheSensorModelsStepsComposedByteForByte) {
  // the robot's palm camera (barrel distortion) over the kitchen counter, lit below nominal and
  // exposed well above it so that the brightest pixels clip, full frame and windows (the dark
  // end's clipping: SensorModelTest.NoiseIsTheModelledVarianceAndClipsToEightBits)
  const auto renderer = PosedRenderer(Kitchen());
  const std::vector<CameraSpec> specs = ReadCameraSpecs(nullptr, Kitchen());
  const auto palm = std::find_if(specs.begin(), specs.end(),
                                 [](const CameraSpec& s) { return s.name == "palm"; });
  ASSERT_NE(palm, specs.end());
  CameraSpec spec = *palm;
  ASSERT_NE(spec.model.dist[0], 0.0);  // the rays carry the lens's distortion
  spec.exposure = 5.0;
  spec.read_noise = 3.0;
  spec.shot_noise = 0.8;
  const int w = spec.model.width_px, h = spec.model.height_px;
  const SensorFaults faults(4);
  for (const cv::Rect window : {cv::Rect(0, 0, w, h), cv::Rect(w / 2 - 37, h / 2 - 19, 75, 41),
                                cv::Rect(w - 7, 3, 7, 5), cv::Rect(1, h - 1, w - 1, 1)}) {
    CameraSensor camera(spec, 4);
    camera.Capture(*renderer, HeadView(), 0.8, faults, FrameRequest::Window(window));
    const CameraFrame frame = camera.Deliver(1.0, faults).at(0);
    RenderedView view;
    renderer->Render(camera.rays(), HeadView(), 0.8, &view, window);
    const cv::Mat expected = ReferenceSensorModel(view.radiance_rgb, spec,
                                                  CameraFrameSeed(4, "palm", 0), window.tl(), w);
    EXPECT_TRUE(BitIdentical(frame.bgr, expected)) << window;
    if (window.area() == w * h) {
      // the counter and its props fill the frame, the brightest of them clip at full scale
      EXPECT_GT(cv::countNonZero(frame.bgr.reshape(1) == 255), 1000);
      EXPECT_GT(cv::countNonZero(frame.bgr.reshape(1) < 250), w * h);
      EXPECT_GT(cv::countNonZero(view.ids >= 0), w * h / 2);
    }
  }
}

TEST(CameraSensorTest, AWindowOutsideTheImageIsABug) {
  const auto renderer = PosedRenderer(LoadInline(kWall));
  CameraSensor camera(TinyCamera("palm"), 1);
  EXPECT_THROW(camera.Capture(*renderer, CameraLookingAlongX({0, 0, 0}), 1.0, SensorFaults(1),
                              FrameRequest::Window(cv::Rect(16, 0, 4, 4))),
               std::invalid_argument);
}

TEST(CameraSensorTest, SkippedFramesKeepTheTimingAndFaultModel) {
  // a camera that skips every frame delivers the same frames at the same times as one that
  // renders them, under drops, a link-down interval and latency; they carry no images
  const Scene scene = LoadInline(kWall);
  const auto renderer = PosedRenderer(scene);
  CameraSpec spec = TinyCamera("palm");
  spec.latency_s = 0.15;
  SensorFaults faults(5);
  faults.AddOff("palm", {1.0, 2.0});
  faults.AddDrop("palm", {0.3, {0.0, 1e6}});
  CameraSensor rendering(spec, 5), skipping(spec, 5);
  std::vector<CameraFrame> rendered, skipped;
  for (int tick = 0; tick <= 400; ++tick) {  // 4 s at 100 Hz
    const double t = tick * 0.01;
    while (rendering.IsDue(t)) {
      rendering.Capture(*renderer, CameraLookingAlongX({0, 0, 0}), 1.0, faults);
    }
    while (skipping.IsDue(t)) {
      skipping.Capture(*renderer, CameraLookingAlongX({0, 0, 0}), 1.0, faults,
                       FrameRequest::Skip());
    }
    for (CameraFrame& f : rendering.Deliver(t, faults)) rendered.push_back(std::move(f));
    for (CameraFrame& f : skipping.Deliver(t, faults)) skipped.push_back(std::move(f));
  }
  ASSERT_EQ(skipped.size(), rendered.size());
  EXPECT_GT(rendered.size(), 10u);
  EXPECT_LT(rendered.size(), 35u);  // 41 slots, 10 of them down, 30 % of the rest dropped
  for (std::size_t i = 0; i < rendered.size(); ++i) {
    EXPECT_EQ(skipped[i].index, rendered[i].index);
    EXPECT_EQ(skipped[i].delivery_time_s, rendered[i].delivery_time_s);
    EXPECT_TRUE(rendered[i].rendered);
    EXPECT_FALSE(skipped[i].rendered);
    EXPECT_TRUE(skipped[i].bgr.empty() && skipped[i].depth_C.empty() && skipped[i].ids.empty());
    EXPECT_TRUE(skipped[i].window.empty());
  }
  EXPECT_EQ(skipping.frames_attempted(), rendering.frames_attempted());
  EXPECT_EQ(skipping.frames_dropped(), rendering.frames_dropped());
  EXPECT_EQ(skipping.frames_lost_link(), rendering.frames_lost_link());
  // queued unrendered; a frame in flight when the link went down was lost at delivery
  EXPECT_GE(skipping.frames_skipped(), skipped.size());
  EXPECT_LE(skipping.frames_skipped(), skipped.size() + 2);
  EXPECT_EQ(skipping.rays_cast(), 0);
  EXPECT_EQ(skipping.shadow_rays(), 0);
  EXPECT_GT(rendering.shadow_rays(), 0);
}

}  // namespace
}  // namespace kitchensim::sim
