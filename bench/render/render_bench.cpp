// Rendering benchmark: our Renderer (instanced geometry, Lambert shading with shadow rays, ids,
// depth) on the default kitchen against a bare Embree loop casting the same primary rays at the
// same geometry, built here directly with Embree calls as one flat world-space scene. Prints the
// throughput ratio of the medians and frames per second per camera on one core.
//
//   build/bench/render/render_bench [--benchmark_repetitions=N]

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <cstdio>
#include <filesystem>
#include <limits>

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

// The head's view: 1.3 m up at the robot's place, looking along +x, 30 deg down at the counter.
Eigen::Isometry3d HeadView() {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 1.3);
  X_WB.linear() = Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).matrix();
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  X_BC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return X_WB * X_BC;
}

// The floor: every shape's tessellation (spheres as Embree spheres, as in the renderer) moved to
// its world pose and put in one scene, no instancing, no shading.
class BareEmbreeKitchen {
 public:
  explicit BareEmbreeKitchen(const sim::Scene& scene) {
    device_ = rtcNewDevice("threads=1");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
      const sim::SceneNode& n = scene.node(i);
      if (!n.shape) continue;
      const Eigen::Isometry3d& X_WN = scene.initial_world_poses()[i];
      RTCGeometry g;
      if (n.shape->kind == sim::Shape::Kind::kSphere) {
        g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
        for (int k = 0; k < 3; ++k) v[k] = static_cast<float>(X_WN.translation()[k]);
        v[3] = static_cast<float>(n.shape->radius);
      } else {
        const sim::TriangleMesh mesh = n.shape->Tessellate();
        g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              mesh.vertices.size()));
        for (std::size_t j = 0; j < mesh.vertices.size(); ++j) {
          const Eigen::Vector3d p_W = X_WN * mesh.vertices[j];
          for (int k = 0; k < 3; ++k) v[3 * j + k] = static_cast<float>(p_W[k]);
        }
        auto* idx = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), mesh.triangles.size()));
        for (std::size_t j = 0; j < mesh.triangles.size(); ++j) {
          for (int k = 0; k < 3; ++k) idx[3 * j + k] = static_cast<unsigned>(mesh.triangles[j][k]);
        }
      }
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene_, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_);
  }
  ~BareEmbreeKitchen() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }

  // One frame of primary rays; returns the number of hits (kept, so nothing is optimised away).
  long Cast(const sim::CameraRays& rays, const Eigen::Isometry3d& X_WC) const {
    const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
    const Eigen::Vector3f p_WC = X_WC.translation().cast<float>();
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    long hits = 0;
    for (const Eigen::Vector3f& d_C : rays.directions()) {
      const Eigen::Vector3f d_W = R_WC * d_C;
      RTCRayHit rh;
      rh.ray.org_x = p_WC.x();
      rh.ray.org_y = p_WC.y();
      rh.ray.org_z = p_WC.z();
      rh.ray.dir_x = d_W.x();
      rh.ray.dir_y = d_W.y();
      rh.ray.dir_z = d_W.z();
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.time = 0.0f;
      rh.ray.mask = 0xFFFFFFFFu;
      rh.ray.id = 0;
      rh.ray.flags = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene_, &context, &rh);
      hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
    return hits;
  }

 private:
  RTCDevice device_;
  RTCScene scene_;
};

const sim::CameraRays& HeadRays() {
  static const sim::CameraRays rays(sim::DefaultCameraSpec("head_left").model);
  return rays;
}

void BM_BareEmbreePrimaryRays(benchmark::State& state) {
  const BareEmbreeKitchen bare(Kitchen());
  long hits = 0;
  for (auto _ : state) hits += bare.Cast(HeadRays(), HeadView());
  benchmark::DoNotOptimize(hits);
}

void BM_RenderHeadFrame(benchmark::State& state) {
  sim::Renderer renderer(std::make_shared<const sim::RenderGeometry>(Kitchen()));
  sim::RenderedView view;
  for (auto _ : state) {
    renderer.SetPoses(Kitchen().initial_world_poses());  // per frame: transforms and a commit
    renderer.Render(HeadRays(), HeadView(), 1.0, &view);
  }
  benchmark::DoNotOptimize(view.depth_C.data);
}

// Whole camera frames as an episode takes them: poses, render, exposure and noise, copies.
void CameraFrames(benchmark::State& state, const std::string& name) {
  sim::Renderer renderer(std::make_shared<const sim::RenderGeometry>(Kitchen()));
  sim::CameraSensor camera(sim::DefaultCameraSpec(name), 1);
  const sim::SensorFaults faults(1);
  std::size_t delivered = 0;
  for (auto _ : state) {
    renderer.SetPoses(Kitchen().initial_world_poses());
    camera.Capture(renderer, HeadView(), 1.0, faults);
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
        }
        if (head > 0 && palm > 0) {
          std::printf("  head camera 640x480 frame  %8.2f ms = %.1f fps per camera\n", head,
                      1000.0 / head);
          std::printf("  palm camera 320x240 frame  %8.2f ms = %.1f fps per camera\n", palm,
                      1000.0 / palm);
        }
      });
}
