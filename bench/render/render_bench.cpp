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

BENCHMARK(BM_BareEmbreePrimaryRays)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_BareEmbreePacketRays)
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
        if (head > 0 && palm > 0) {
          std::printf("  head camera 640x480 frame  %8.2f ms = %.1f fps per camera\n", head,
                      1000.0 / head);
          std::printf("  palm camera 320x240 frame  %8.2f ms = %.1f fps per camera\n", palm,
                      1000.0 / palm);
        }
      });
}
