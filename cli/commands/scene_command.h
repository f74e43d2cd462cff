#pragma once

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim scene FILE`: the scene tree with world poses, shapes, masses and tags.
void AddSceneCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
