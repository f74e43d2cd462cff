#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace kitchensim::cli {

/// Runs the `kitchensim` command line. Returns the process exit code: 0 on success, 2 for
/// invalid input or usage (a `file:line: key: message` line on `err`), 1 for an internal failure.
int RunCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace kitchensim::cli
