// Rendering benchmark: our Renderer (instanced geometry, Lambert shading with shadow rays, ids,
// depth) on the default kitchen against a bare Embree loop casting the same primary rays at the
// same geometry, built here directly with Embree calls as one flat world-space scene. Prints the
// throughput ratio of the medians and frames per second per camera on one core.
//
//   build/bench/render/render_bench [--benchmark_repetitions=N]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "bench/common/bare_embree_kitchen.h"
#include "bench/common/ratio_reporter.h"
#include "sim/render/camera_config.h"
#include "sim/render/camera_sensor.h"
#include "sim/render/renderer.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::bench {
namespace {

const sim::Scene& Kitchen() {
  static sim::MeshCache meshes;
  static const sim::Scene scene = sim::LoadScene(
      std::filesystem::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml", meshes);
  return scene;
}

const sim::CameraRays& HeadRays() {
  static const sim::CameraRays rays(sim::DefaultCameraSpec("reference").model);
  return rays;
}

void BM_BareEmbreePrimaryRays(benchmark::State& state) {
  const BareEmbreeKitchen bare(Kitchen());
  long hits = 0;
  for (auto _ : state) hits += bare.Cast(HeadRays(), KitchenHeadView());
  benchmark::DoNotOptimize(hits);
}

void BM_BareEmbreePacketRays(benchmark::State& state) {
  const BareEmbreeKitchen bare(Kitchen());
  long hits = 0;
  for (auto _ : state) hits += bare.CastPackets(HeadRays(), KitchenHeadView());
  benchmark::DoNotOptimize(hits);
}

// The floor of the head view's shadow rays: the same view's hits to the kitchen's two lights,
// made once, cast by bare Embree in packets of 16 per tile and light.
void BM_BareEmbreeShadowRays(benchmark::State& state) {
  const BareEmbreeKitchen bare(Kitchen());
  const BareEmbreeKitchen::ShadowPackets packets =
      bare.MakeShadowPackets(HeadRays(), KitchenHeadView());
  long blocked = 0;
  for (auto _ : state) blocked += bare.CastShadows(packets);
  benchmark::DoNotOptimize(blocked);
  state.counters["shadow_rays"] = static_cast<double>(packets.count);
}

void BM_RenderHeadFrame(benchmark::State& state) {
  sim::Renderer renderer(std::make_shared<const sim::RenderGeometry>(Kitchen()));
  sim::RenderedView view;
  for (auto _ : state) {
    renderer.SetPoses(Kitchen().initial_world_poses());  // per frame: transforms and a commit
    renderer.Render(HeadRays(), KitchenHeadView(), 1.0, &view);
  }
  benchmark::DoNotOptimize(view.depth_C.data);
}

// Whole camera frames as an episode takes them: poses, render, exposure and noise, copies.
void CameraFrames(benchmark::State& state, const std::string& name) {
  sim::Renderer renderer(std::make_shared<const sim::RenderGeometry>(Kitchen()));
  // the kitchen robot's camera, as its sensors file defines it
  const std::vector<sim::CameraSpec> specs = sim::ReadCameraSpecs(nullptr, Kitchen());
  const auto spec = std::find_if(specs.begin(), specs.end(),
                                 [&](const sim::CameraSpec& s) { return s.name == name; });
  sim::CameraSensor camera(*spec, 1);
  const sim::SensorFaults faults(1);
  std::size_t delivered = 0;
  for (auto _ : state) {
    renderer.SetPoses(Kitchen().initial_world_poses());
    camera.Capture(renderer, KitchenHeadView(), 1.0, faults);
    delivered += camera.Deliver(1e9, faults).size();
  }
  benchmark::DoNotOptimize(delivered);
}
void BM_HeadCameraFrame(benchmark::State& state) { CameraFrames(state, "head_left"); }
void BM_PalmCameraFrame(benchmark::State& state) { CameraFrames(state, "palm"); }

// The sensor model as it was before issue 19, kept here as the reference of the fused pass:
// whole-image OpenCV array operations (scale, sigma, sqrt, OpenCV's ziggurat normal fill in raster
// order, multiply-add, convert, channel swap), six passes over the pixels.
cv::Mat ExposeImageMultiPass(const cv::Mat& radiance_rgb, const sim::CameraSpec& spec,
                             std::uint64_t seed) {
  const cv::Mat signal = radiance_rgb.reshape(1) * (255.0 * spec.exposure);
  cv::Mat sigma = cv::max(signal, 0.0) * spec.shot_noise + spec.read_noise * spec.read_noise;
  cv::sqrt(sigma, sigma);
  cv::Mat noise(signal.size(), CV_32F);
  cv::RNG random(seed);
  random.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat rgb;
  cv::Mat(signal + sigma.mul(noise)).convertTo(rgb, CV_8U);
  cv::Mat bgr;
  cv::cvtColor(rgb.reshape(3), bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// A head frame's radiance, rendered once.
const cv::Mat& HeadRadiance() {
  static const cv::Mat radiance = [] {
    sim::Renderer renderer(std::make_shared<const sim::RenderGeometry>(Kitchen()));
    renderer.SetPoses(Kitchen().initial_world_poses());
    sim::RenderedView view;
    renderer.Render(HeadRays(), KitchenHeadView(), 1.0, &view);
    return view.radiance_rgb;
  }();
  return radiance;
}

void BM_SensorModelMultiPass(benchmark::State& state) {
  const sim::CameraSpec spec = sim::DefaultCameraSpec("head_left");
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(ExposeImageMultiPass(HeadRadiance(), spec, ++seed));
}

void BM_SensorModelFused(benchmark::State& state) {
  const sim::CameraSpec spec = sim::DefaultCameraSpec("head_left");
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(sim::ExposeImage(HeadRadiance(), spec, ++seed));
}

// Shadows: the frame without shadow rays (what shadows cost is the difference) and, as the
// alternative, the rays that only building shadow maps of the kitchen's two lights takes at their
// poses: a depth cube of 6 faces of n x n around the point light and one n x n face for the
// directional light, cast by bare Embree in 4x4 packets. Lookups and filtering would come on top,
// so this is a lower bound of a shadow-mapped frame's shadow cost. A map serves every camera
// rendered with the same poses (all three at most, the head pair at 15 Hz and the palm at 30 Hz).
void BM_ShadowMapBuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const BareEmbreeKitchen bare(Kitchen());
  const sim::CameraRays face(sim::PinholeFromFov(n, n, 90.0));
  // the six faces of a cube at the ceiling light, and the window light's view of the counter
  std::vector<Eigen::Isometry3d> views;
  const Eigen::Vector3d p_WL(0.0, 0.0, 2.45);
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                   Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  for (const Eigen::Vector3d& z : axes) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d x = z.unitOrthogonal();
    X.linear() << x, z.cross(x), z;
    X.translation() = p_WL;
    views.push_back(X);
  }
  views.push_back(KitchenHeadView());  // stands in for the directional light's n x n map
  long hits = 0;
  for (auto _ : state) {
    for (const Eigen::Isometry3d& X : views) hits += bare.CastPackets(face, X);
  }
  benchmark::DoNotOptimize(hits);
  state.counters["rays"] = 7.0 * n * n;
}

// The palm camera's view as it grasps: 0.35 m above the counter's props, looking straight down.
Eigen::Isometry3d KitchenPalmView() {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // x_C = -y_W, y_C = -x_W, z_C = -z_W
  X_WC.translation() = Eigen::Vector3d(0.85, 0.2, 1.25);
  return X_WC;
}

const sim::CameraRays& PalmRays() {
  static const sim::CameraRays rays = [] {
    const std::vector<sim::CameraSpec> specs = sim::ReadCameraSpecs(nullptr, Kitchen());
    return sim::CameraRays(std::find_if(specs.begin(), specs.end(), [](const sim::CameraSpec& s) {
                             return s.name == "palm";
                           })->model);
  }();
  return rays;
}

// One view rendered as an episode renders it (poses set and committed per frame), with shadow
// rays (argument 1) or without (0): what shadows cost is the difference. Counter: shadow rays
// per frame. Embree's other ways of casting the same shadow rays were measured against one
// packet of 16 per tile and light and lost on both views (commit 0710657: two packets of 8
// +28 % / +21 % frame time, rtcOccluded1M streams +20 % coherent, +170 % incoherent).
void ShadowView(benchmark::State& state, bool palm) {
  sim::RenderOptions options;
  options.cast_shadows = state.range(0) != 0;
  sim::Renderer renderer(std::make_shared<const sim::RenderGeometry>(Kitchen()), options);
  sim::RenderedView view;
  const sim::CameraRays& rays = palm ? PalmRays() : HeadRays();
  const Eigen::Isometry3d X_WC = palm ? KitchenPalmView() : KitchenHeadView();
  for (auto _ : state) {
    renderer.SetPoses(Kitchen().initial_world_poses());
    renderer.Render(rays, X_WC, 1.0, &view);
  }
  state.counters["shadow_rays"] = static_cast<double>(view.shadow_rays);
  benchmark::DoNotOptimize(view.depth_C.data);
}
void BM_ShadowHead(benchmark::State& state) { ShadowView(state, false); }
void BM_ShadowPalm(benchmark::State& state) { ShadowView(state, true); }

BENCHMARK(BM_ShadowHead)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ShadowPalm)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);

BENCHMARK(BM_BareEmbreePrimaryRays)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_BareEmbreePacketRays)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_BareEmbreeShadowRays)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_RenderHeadFrame)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_HeadCameraFrame)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_PalmCameraFrame)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_SensorModelMultiPass)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_SensorModelFused)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ShadowMapBuild)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace kitchensim::bench

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv, [](const kitchensim::bench::MedianReporter& reporter) {
        const double bare = reporter.Median("BM_BareEmbreePrimaryRays");
        const double packets = reporter.Median("BM_BareEmbreePacketRays");
        const double ours = reporter.Median("BM_RenderHeadFrame");
        const double head = reporter.Median("BM_HeadCameraFrame");
        const double palm = reporter.Median("BM_PalmCameraFrame");
        if (bare > 0 && ours > 0) {
          std::printf(
              "\nrendering, default kitchen, 640x480 head view (medians of 9, one core):\n");
          std::printf("  bare Embree primary rays   %8.2f ms/frame\n", bare);
          std::printf(
              "  kitchensim Renderer        %8.2f ms/frame (shading, shadows, depth, ids)\n", ours);
          std::printf("  throughput ours / bare     %8.3f  (target >= 0.7)\n", bare / ours);
          if (packets > 0) {
            std::printf("  bare Embree, 4x4 packets   %8.2f ms/frame\n", packets);
            std::printf("  throughput ours / packets  %8.3f  (ours adds shading, 2 shadow rays)\n",
                        packets / ours);
          }
        }
        const double multi = reporter.Median("BM_SensorModelMultiPass");
        const double fused = reporter.Median("BM_SensorModelFused");
        if (multi > 0 && fused > 0) {
          std::printf("\nsensor model (exposure, noise, quantisation) on a 640x480 frame:\n");
          std::printf("  multi-pass, ziggurat stream (before)  %8.3f ms\n", multi);
          std::printf("  one pass, counter-based noise         %8.3f ms\n", fused);
          std::printf("  ratio fused / multi-pass              %8.3f\n", fused / multi);
        }
        const double map256 = reporter.Median("BM_ShadowMapBuild/256");
        const double map512 = reporter.Median("BM_ShadowMapBuild/512");
        std::printf("\nshadows (two lights), frame with and without shadow rays:\n");
        for (const char* view : {"Head", "Palm"}) {
          const std::string name = std::string("BM_Shadow") + view;
          const double with = reporter.Median(name + "/1"), without = reporter.Median(name + "/0");
          const double rays = reporter.Counter(name + "/1", "shadow_rays");
          if (with <= 0 || without <= 0 || rays <= 0) continue;
          std::printf(
              "  %s view  %7.3f ms - %7.3f ms = %6.3f ms, %4.1f %% of the frame, %.0f k "
              "shadow rays, %.1f ns each\n",
              view, with, without, with - without, 100.0 * (with - without) / with, rays / 1e3,
              1e6 * (with - without) / rays);
        }
        const double bare_shadow = reporter.Median("BM_BareEmbreeShadowRays");
        const double bare_shadow_rays = reporter.Counter("BM_BareEmbreeShadowRays", "shadow_rays");
        if (bare_shadow > 0 && bare_shadow_rays > 0) {
          std::printf(
              "  bare Embree, the head view's hits to both lights in packets: %.3f ms, "
              "%.0f k rays, %.1f ns each\n",
              bare_shadow, bare_shadow_rays / 1e3, 1e6 * bare_shadow / bare_shadow_rays);
        }
        const double head_rays =
            reporter.Median("BM_ShadowHead/1") - reporter.Median("BM_ShadowHead/0");
        if (map256 > 0 && map512 > 0 && head_rays > 0) {
          std::printf("  shadow maps, build only, 256 / 512    %8.3f / %.3f ms per pose\n", map256,
                      map512);
          std::printf("  ratio maps(256) / head rays, 1 and 3 full frames per pose  %6.2f  %6.2f\n",
                      map256 / head_rays, map256 / (3 * head_rays));
        }
        if (head > 0 && fused > 0) {
          std::printf("\nsensor model share of a head camera frame: %.3f / %.3f ms = %.1f %%\n",
                      fused, head, 100.0 * fused / head);
        }
        if (head > 0 && palm > 0) {
          std::printf("  head camera 640x480 frame  %8.2f ms = %.1f fps per camera\n", head,
                      1000.0 / head);
          std::printf("  palm camera 320x240 frame  %8.2f ms = %.1f fps per camera\n", palm,
                      1000.0 / palm);
        }
      });
}
