#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "cli/frame_export.h"
#include "cli/scenario.h"

namespace kitchensim::cli {

/// The frame-export options of `run` and `replay`, as given.
struct FrameOptions {
  std::string frames;  ///< CAMERA[,CAMERA...][@RATE]; empty: no frames
  bool depth = false;
  bool ids = false;
  bool video = false;
};

/// Adds --frames, --frames-depth, --frames-ids and --video to a command.
void AddFrameOptions(CLI::App& command, FrameOptions& options);

/// The exporter the options ask for, writing under RUN_DIR/frames; null without --frames.
/// @throws InputError for --frames-depth, --frames-ids or --video without --frames, and as
///         FrameExporter.
std::unique_ptr<FrameExporter> MakeFrameExporter(const FrameOptions& options,
                                                 const Scenario& scenario,
                                                 const std::filesystem::path& run_dir,
                                                 std::ostream& log);

/// ", N frames of CAMERA (M of ...) in DIR" for the command's last line; empty without one.
std::string DescribeFrames(const FrameExporter* exporter);

}  // namespace kitchensim::cli
