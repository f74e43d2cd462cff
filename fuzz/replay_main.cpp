// The regression build of a fuzz target (no libFuzzer): runs the target once on each file named,
// or on each file of each folder named, as libFuzzer would, so that every input that ever
// crashed a target and every seed stays a test in the ordinary suite (ctest -R fuzz_).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"

namespace {

void RunOne(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  int files = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path path = argv[i];
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
        if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
        RunOne(entry.path());
        ++files;
      }
    } else if (std::filesystem::exists(path)) {
      RunOne(path);
      ++files;
    }
  }
  std::printf("%d inputs ran without a crash\n", files);
  return 0;
}
