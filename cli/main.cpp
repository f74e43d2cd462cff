#include <iostream>
#include <string>
#include <vector>

#include "cli/app.h"
#include "common/temporary_file_cleanup.h"

int main(int argc, char** argv) {
  // Ctrl-C or a job scheduler's SIGTERM leaves no temporary output file behind
  kitchensim::InstallTemporaryFileCleanup();
  std::vector<std::string> args(argv, argv + argc);
  return kitchensim::cli::RunCommandLine(args, std::cout, std::cerr);
}
