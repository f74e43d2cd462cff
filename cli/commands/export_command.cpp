#include "cli/commands/export_command.h"

#include <memory>

#include "cli/option_checks.h"
#include "cli/physics_fault_record.h"
#include "cli/scenario.h"
#include "common/random.h"
#include "common/yaml_node.h"
#include "sim/physics/physics_world.h"
#include "sim/scene/gltf_export.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::cli {
namespace {

struct ExportOptions {
  std::string file;
  std::string out;
  double time_s = 0.0;
};

}  // namespace

void AddExportCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Export a scene (or a scenario's scene) as glTF, at time 0 or after T seconds");
  cmd->add_option("file", options->file, "Scene or scenario file (YAML)")->required();
  cmd->add_option("--out", options->out, "Output .glb or .gltf file")->required();
  cmd->add_option("--time", options->time_s, "Simulate this many seconds first")
      ->check(NumberIn("--time", 0, kMaxDurationS, "s"));
  cmd->callback([options, &context] {
    sim::MeshCache meshes;
    // a scenario names its scene; a scene has nodes
    const YamlNode root = YamlNode::LoadFile(options->file);
    std::shared_ptr<const sim::Scene> scene;
    std::optional<Scenario> scenario;
    if (root.IsMap() && root.Has("scene")) {
      scenario = LoadScenario(options->file, meshes);
      scene = scenario->scene;
    } else {
      scene = std::make_shared<const sim::Scene>(sim::LoadScene(options->file, meshes));
    }
    std::vector<Eigen::Isometry3d> X_WN = scene->initial_world_poses();
    if (options->time_s > 0) {
      sim::PhysicsWorld world(*scene, scenario ? scenario->physics : sim::PhysicsConfig{});
      std::optional<sim::DisturbanceSchedule> disturbances;
      if (scenario) {
        disturbances.emplace(scenario->disturbances,
                             RandomStream(scenario->seed).Derive("disturbances"));
        disturbances->Begin(world);
      }
      sim::PhysicsMonitor monitor(world);
      while (world.time() < options->time_s - 1e-9) {
        if (disturbances) disturbances->BeforeStep(world, world.time() + world.dt());
        world.Step();
        StopOnPhysicsFault(monitor, options->file);
      }
      X_WN = world.world_poses();
    }
    sim::ExportGltf(*scene, X_WN, options->out);
    context.out << "wrote " << options->out << " (" << scene->nodes().size()
                << " nodes at t = " << options->time_s << " s)\n";
  });
}

}  // namespace kitchensim::cli
