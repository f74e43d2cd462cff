#include "cli/output_format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "common/input_error.h"

namespace kitchensim::cli {

void CheckOutputExtension(const std::string& path, const std::string& option,
                          const std::vector<std::string>& extensions, const std::string& format) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status)) {
    return;  // written through as it is: /dev/null, a FIFO
  }
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) return;
  std::string expected;
  for (const std::string& e : extensions) expected += (expected.empty() ? "" : " or ") + e;
  throw InputError(
      "<command line>", 0, option,
      "expected a " + expected + " file name (" + format + " is written), found '" + path + "'");
}

}  // namespace kitchensim::cli
