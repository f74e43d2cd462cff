#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim locate`: one object's position from a stereo pair (--left, --right) or a single
/// image with a known object size (--image, --size-m), with a calibration in OpenCV FileStorage
/// YAML, printed (or written with --out) as CSV: a header and one row in the camera frame
/// (OpenCV optical, the left camera for a pair) with the covariance diagonal and the quality
/// features. Missing or unreadable images, images whose size differs from the calibration and
/// malformed calibrations are input errors (exit code 2).
void AddLocateCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
