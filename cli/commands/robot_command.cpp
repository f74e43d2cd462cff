#include "cli/commands/robot_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "cli/asset_argument.h"
#include "cli/load_warnings.h"
#include "control/arm/kinematic_model.h"

namespace kitchensim::cli {
namespace {

struct RobotOptions {
  std::string urdf;
  std::vector<std::string> package_paths;
};

// Ten significant digits: what URDF files write, without the round-off of sums and conversions.
std::string Number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

std::string Padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

void PrintRobot(const control::KinematicModel& model, const std::string& file, std::ostream& out) {
  const auto& links = model.links();
  const auto& joints = model.joints();
  std::size_t name_width = 4;
  for (const auto& link : links) name_width = std::max(name_width, link.name.size() + 2);
  for (const auto& joint : joints) name_width = std::max(name_width, joint.name.size() + 2);

  out << "robot " << model.name() << "\n";
  out << "file " << file << "\n";
  out << "root " << links.front().name << "\n";
  out << "total_mass_kg " << Number(model.total_mass()) << "\n";
  out << "moving_joints " << model.num_positions() << "\n";

  out << "\nlinks " << links.size() << "\n";
  out << "  " << Padded("name", name_width) << Padded("mass_kg", 12) << "parent_joint\n";
  for (std::size_t i = 0; i < links.size(); ++i) {
    const auto& link = links[i];
    out << "  " << Padded(link.name, name_width)
        << Padded(link.has_inertial ? Number(link.mass) : "-", 12)
        << (link.parent_joint >= 0 ? joints[link.parent_joint].name : "-") << "\n";
  }

  out << "\njoints " << joints.size() << "\n";
  out << "  " << Padded("name", name_width) << Padded("type", 12) << Padded("parent", name_width)
      << Padded("child", name_width) << Padded("lower", 16) << Padded("upper", 16)
      << Padded("velocity", 10) << "effort\n";
  for (const auto& joint : joints) {
    out << "  " << Padded(joint.name, name_width) << Padded(JointTypeName(joint.type), 12)
        << Padded(links[joint.parent_link].name, name_width)
        << Padded(links[joint.child_link].name, name_width);
    if (joint.type == JointType::kFixed) {
      out << "-\n";
      continue;
    }
    out << Padded(Number(joint.limits.lower), 16) << Padded(Number(joint.limits.upper), 16)
        << Padded(Number(joint.limits.velocity), 10) << Number(joint.limits.effort);
    if (joint.mimic) {
      out << "  mimics " << model.position_names()[joint.position_index] << " x"
          << Number(joint.multiplier) << " + " << Number(joint.offset);
    }
    out << "\n";
  }
  out << "  units: rad, rad/s, N m for revolute and continuous joints; m, m/s, N for prismatic\n";

  const std::vector<int> leaves = model.LeafLinks();
  out << "\nchains " << leaves.size() << " (root to each leaf; [moving joints])\n";
  for (int leaf : leaves) {
    const control::KinematicChain chain = model.Chain(0, leaf);
    out << "  ";
    for (std::size_t k = 0; k < chain.links.size(); ++k) {
      out << (k ? " -> " : "") << links[chain.links[k]].name;
    }
    out << "  [" << chain.position_indices.size();
    for (int i : chain.position_indices) out << " " << model.position_names()[i];
    out << "]\n";
  }

  std::vector<int> frames;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (model.IsFrame(static_cast<int>(i))) frames.push_back(static_cast<int>(i));
  }
  out << "\nframes " << frames.size() << " (massless links without geometry on fixed joints)\n";
  for (int frame : frames) {
    out << "  " << Padded(links[frame].name, name_width) << "on "
        << links[links[frame].parent_link].name << "\n";
  }
}

}  // namespace

void AddRobotCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<RobotOptions>();
  CLI::App* command = app.add_subcommand(
      "robot",
      "Load and check a URDF robot; print its links, joints, limits, mass, chains and named\n"
      "frames. package:// mesh paths resolve through --package-path, $ROS_PACKAGE_PATH, the\n"
      "ROS layout and PyBullet's fallbacks (the path after package:// relative to the URDF's\n"
      "folder and its parents); urdfdom's warnings are printed once.\n"
      "Exit codes: 0 loaded, 2 invalid input, 1 internal error.");
  command->add_option("urdf", options->urdf, "the URDF file")
      ->required()
      ->transform(AssetArgument());
  command->add_option("--package-path", options->package_paths,
                      "folder where package:// and relative mesh URIs are also looked for "
                      "(repeatable; before $ROS_PACKAGE_PATH and PyBullet's fallbacks)");
  command->callback([options, &context] {
    std::vector<std::filesystem::path> search_path(options->package_paths.begin(),
                                                   options->package_paths.end());
    const RobotDescription description = LoadRobotDescription(options->urdf, search_path);
    PrintUrdfWarnings(description, context.err);
    const control::KinematicModel model(description);
    PrintRobot(model, options->urdf, context.out);
  });
}

}  // namespace kitchensim::cli
