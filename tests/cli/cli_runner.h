#pragma once

// Runs the kitchensim command line in-process for tests: the exit code, and what it printed.

#include <sstream>
#include <string>
#include <vector>

#include "cli/app.h"

namespace kitchensim::cli {

/// `args` without the program name; `out` and `err` receive stdout and stderr when given.
inline int RunCli(std::vector<std::string> args, std::string* out = nullptr,
                  std::string* err = nullptr) {
  args.insert(args.begin(), "kitchensim");
  std::ostringstream o, e;
  const int code = RunCommandLine(args, o, e);
  if (out) *out = o.str();
  if (err) *err = e.str();
  return code;
}

}  // namespace kitchensim::cli
