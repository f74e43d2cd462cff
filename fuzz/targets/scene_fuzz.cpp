// The scene loader and what it feeds: an input is a scene file and, after a line "#---", a
// second file the scene may include as part.yaml. A scene that loads must also build a Bullet
// world, step it and commit an Embree scene: nothing a scene can say may abort inside them.

#include "fuzz/fuzz_support.h"
#include "sim/physics/physics_monitor.h"
#include "sim/physics/physics_world.h"
#include "sim/render/camera_config.h"
#include "sim/render/renderer.h"
#include "sim/scene/scene_loader.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sim::MeshCache meshes;  // the shipped meshes, loaded once
  const auto [scene_text, part_text] = fuzz::SplitTwoFiles(fuzz::AsText(data, size));
  fuzz::WriteInput("part.yaml", part_text);
  const auto path = fuzz::WriteInput("scene.yaml", scene_text);
  fuzz::ExpectOnlyInputErrors([&] {
    const sim::Scene scene = sim::LoadScene(path, meshes);
    sim::PhysicsWorld world(scene, sim::PhysicsConfig{});
    sim::PhysicsMonitor monitor(world);
    for (int step = 0; step < 3 && !monitor.Check(); ++step) world.Step();
    const auto geometry = std::make_shared<const sim::RenderGeometry>(scene);
    sim::Renderer renderer(geometry);
    renderer.SetPoses(world.world_poses());
    const sim::CameraRays rays(sim::PinholeFromFov(8, 6, 60.0));
    sim::RenderedView view;
    renderer.Render(rays, Eigen::Isometry3d::Identity(), 1.0, &view);
  });
  return 0;
}
