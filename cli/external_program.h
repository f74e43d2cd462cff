#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace kitchensim::cli {

/// The executable `name` as the shell would find it on $PATH, or nothing.
std::optional<std::filesystem::path> FindOnPath(const std::string& name);

/// How a program ended: its exit code (or 128 + signal) and what it wrote to stderr.
struct ProgramResult {
  int exit_code = 0;
  std::string error_output;
};

/// Runs `program` with `arguments` (no shell, no standard input, standard output discarded)
/// and waits for it. @throws std::runtime_error when it cannot be started.
ProgramResult RunProgram(const std::filesystem::path& program,
                         const std::vector<std::string>& arguments);

}  // namespace kitchensim::cli
