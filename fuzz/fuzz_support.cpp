#include "fuzz/fuzz_support.h"

#include <stdlib.h>

#include <cstdio>
#include <fstream>
#include <system_error>

namespace kitchensim::fuzz {
namespace {

namespace fs = std::filesystem;

// Removes the folder at exit (libFuzzer ends by exit(), a crash leaves it for inspection).
struct WorkFolder {
  fs::path path;
  WorkFolder() {
    std::string text = (fs::temp_directory_path() / "kitchensim-fuzz-XXXXXX").string();
    if (::mkdtemp(text.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    path = text;
    const fs::path assets = fs::path(KITCHENSIM_SOURCE_DIR) / "assets";
    for (const char* folder : {"meshes", "robots", "fuzzy", "skills", "tasks", "audio", "scenes",
                               "scenarios", "sweeps"}) {
      fs::create_directory_symlink(assets / folder, path / folder);
    }
    fs::create_directories(path / "input");
    for (const auto& entry : fs::directory_iterator(assets / "scenes")) {
      fs::create_symlink(entry.path(), path / "input" / entry.path().filename());
    }
  }
  ~WorkFolder() {
    std::error_code ignored_at_exit;
    fs::remove_all(path, ignored_at_exit);
  }
};

}  // namespace

const fs::path& WorkDir() {
  static const WorkFolder folder;
  return folder.path;
}

fs::path WriteInput(const std::string& name, std::string_view bytes) {
  const fs::path path = WorkDir() / "input" / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

std::pair<std::string_view, std::string_view> SplitTwoFiles(std::string_view text) {
  constexpr std::string_view kSeparator = "\n#---\n";
  const std::size_t at = text.find(kSeparator);
  if (at == std::string_view::npos) return {text, {}};
  return {text.substr(0, at), text.substr(at + kSeparator.size())};
}

}  // namespace kitchensim::fuzz
