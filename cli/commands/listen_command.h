#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands/commands.h"

namespace kitchensim::cli {

/// `kitchensim listen [SCENARIO] --out mic.wav [--duration S] [--seed N] [--format F]`: runs an
/// episode of the scenario (the default one without SCENARIO) and writes what its microphone
/// array heard as a multichannel WAV file (WAVE_FORMAT_EXTENSIBLE), one channel per microphone in
/// the array file's order, at the audio sample rate, from time 0 to the last whole 10 ms block of
/// the episode; 1.0 full scale is 20 Pa (cli::kWavFullScalePa). Format float (default, exact) or
/// pcm16. `kitchensim localize mic.wav --array <the array file>` finds the episode's events.
/// A scenario without a microphone array (no array node in its scene, or audio disabled) is an
/// input error (exit code 2); the file is written atomically, never half.
void AddListenCommand(CLI::App& app, CommandContext& context);

}  // namespace kitchensim::cli
