#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim robot FILE.urdf [--package-path DIR]...`: loads and checks a URDF and prints its
/// links, joints (type, parent, child, limits), total mass, the chains from the root to every
/// leaf and the named frames (mounts). A bad URDF is an InputError: exit code 2.
void AddRobotCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
