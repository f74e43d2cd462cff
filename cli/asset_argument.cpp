#include "cli/asset_argument.h"

#include <filesystem>

#include "cli/scenario.h"

namespace kitchensim::cli {

std::string ResolveAssetArgument(const std::string& path) {
  const std::filesystem::path given(path);
  std::error_code ec;
  if (given.empty() || given.is_absolute() || std::filesystem::exists(given, ec)) return path;
  auto part = given.begin();
  if (*part != "assets") return path;
  std::filesystem::path rest;
  for (++part; part != given.end(); ++part) rest /= *part;
  const std::filesystem::path installed = AssetsDirectory() / rest;
  return std::filesystem::exists(installed, ec) ? installed.string() : path;
}

CLI::Validator AssetArgument() {
  return CLI::Validator(
      [](std::string& value) {
        value = ResolveAssetArgument(value);
        return std::string();
      },
      "", "asset");
}

}  // namespace kitchensim::cli
