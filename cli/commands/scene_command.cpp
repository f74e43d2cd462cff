#include "cli/commands/scene_command.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/asset_argument.h"
#include "cli/load_warnings.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::cli {
namespace {

const char* BodyTypeName(sim::BodySpec::Type t) {
  switch (t) {
    case sim::BodySpec::Type::kStatic:
      return "static";
    case sim::BodySpec::Type::kDynamic:
      return "dynamic";
    case sim::BodySpec::Type::kKinematic:
      return "kinematic";
  }
  return "?";
}

void PrintNode(const sim::Scene& scene, int index, int depth, std::ostream& out) {
  const sim::SceneNode& n = scene.node(index);
  const Eigen::Isometry3d& X_WN = scene.initial_world_poses()[index];
  const Eigen::Vector3d rpy = X_WN.linear().eulerAngles(2, 1, 0).reverse() * 180.0 / M_PI;
  char pose[160];
  std::snprintf(pose, sizeof(pose), "xyz [%.3f, %.3f, %.3f] rpy_deg [%.1f, %.1f, %.1f]",
                X_WN.translation().x(), X_WN.translation().y(), X_WN.translation().z(), rpy.x(),
                rpy.y(), rpy.z());
  out << std::string(2 * depth, ' ') << n.name << "  " << pose;
  if (n.shape) out << "  " << n.shape->Describe();
  if (n.body) {
    out << "  " << BodyTypeName(n.body->type);
    if (n.body->type == sim::BodySpec::Type::kDynamic) {
      char mass[64];
      std::snprintf(mass, sizeof(mass), " %.3g kg", n.body->mass_kg);
      out << mass;
    }
  }
  if (n.acoustic != sim::AcousticMaterial::kNone) {
    out << "  " << sim::AcousticMaterialName(n.acoustic);
  }
  if (n.light) out << "  light";
  if (!n.tags.empty()) {
    out << "  [";
    for (std::size_t i = 0; i < n.tags.size(); ++i) out << (i ? ", " : "") << n.tags[i];
    out << "]";
  }
  out << "\n";
  for (const int child : n.children) PrintNode(scene, child, depth + 1, out);
}

}  // namespace

void AddSceneCommand(CLI::App& app, CommandContext& context) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd =
      app.add_subcommand("scene", "Print a scene's tree with world poses, shapes, masses and tags");
  cmd->add_option("file", *file, "Scene file (YAML)")->required()->transform(AssetArgument());
  cmd->callback([file, &context] {
    sim::MeshCache meshes;
    const sim::Scene scene = sim::LoadScene(*file, meshes);
    PrintUrdfWarnings(scene, context.err);
    double total_mass = 0.0;
    int dynamic = 0;
    for (const auto& n : scene.nodes()) {
      if (n.body && n.body->type == sim::BodySpec::Type::kDynamic) {
        total_mass += n.body->mass_kg;
        ++dynamic;
      }
    }
    context.out << "scene " << scene.name() << ": " << scene.nodes().size() << " nodes, " << dynamic
                << " dynamic bodies (" << total_mass << " kg)\n";
    for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
      if (scene.node(i).parent < 0) PrintNode(scene, i, 1, context.out);
    }
    for (const auto& r : scene.robots()) {
      context.out << "  robot " << r.name << ": " << r.urdf.string() << "\n";
    }
  });
}

}  // namespace kitchensim::cli
