#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim localize REC.wav --array mics.yaml [--out events.csv] [--classifier FILE]`:
/// detects, localises and classifies the sound events of any multichannel recording (simulated
/// or real) and writes one CSV row per event (to stdout without --out):
///   time_s, azimuth_deg, elevation_deg (array frame), class, confidence (of the class),
///   snr_db, peak_sharpness, direction_confidence, duration_s
/// A recording whose channel count differs from the array's microphone count, and malformed WAV
/// or array files, are input errors (exit code 2).
void AddLocalizeCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
