#include <iostream>
#include <string>
#include <vector>

#include "cli/app.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  return kitchensim::cli::RunCommandLine(args, std::cout, std::cerr);
}
