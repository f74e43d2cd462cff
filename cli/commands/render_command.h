#pragma once

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim render SCENARIO --camera NAME --time T --out frame.png [--depth D] [--ids I]`:
/// simulates the scenario (physics and disturbances) to T and writes what the camera sees, with
/// its calibration as OpenCV FileStorage YAML beside the image.
void AddRenderCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
