#pragma once

// What every fuzz target shares: a private folder beside the assets, where the fuzzed input is
// written as the file its loader reads, and the one rule of every target: a loader may reject
// its input only with an InputError. Anything else (another exception, a crash, a sanitizer
// report, a hang) is a bug, which libFuzzer reports with the input that caused it.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "common/input_error.h"

namespace kitchensim::fuzz {

/// The process's fuzzing folder, made on first use and removed at exit:
///   input/      where inputs are written, beside links to every shipped scene (for includes)
///   meshes/, robots/, fuzzy/, skills/, tasks/, audio/, scenes/, scenarios/, sweeps/
///               links to the asset folders, so that the paths the shipped files name resolve
const std::filesystem::path& WorkDir();

/// Writes `bytes` as WorkDir()/input/`name` and returns its path.
std::filesystem::path WriteInput(const std::string& name, std::string_view bytes);

/// The input as text.
inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// An input holding two files: the text before and after the first line "#---".
std::pair<std::string_view, std::string_view> SplitTwoFiles(std::string_view text);

/// Runs a loader on the input. InputError is its way to refuse; every other exception escapes
/// and ends the run as a crash.
template <typename Load>
void ExpectOnlyInputErrors(Load&& load) {
  try {
    load();
  } catch (const InputError&) {
    // the loader did its job
  }
}

}  // namespace kitchensim::fuzz

/// The entry point of every target (libFuzzer's; in the regression build, replay_main.cpp calls
/// it for each file).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
