#pragma once

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim export FILE --out scene.glb [--time T]`: the scene (or a scenario's scene, with
/// its disturbances) as glTF, at time 0 or after simulating T seconds.
void AddExportCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
