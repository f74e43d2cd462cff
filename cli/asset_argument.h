#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace kitchensim::cli {

/// A command-line input as the README writes it, `assets/scenarios/02_approach_switching.yaml`:
/// a relative path that names no file in the working folder and starts with `assets/` is taken
/// from AssetsDirectory() (an installed binary's share/kitchensim/assets, or KITCHENSIM_ASSETS),
/// so the README's commands work from any folder. Any other path is returned as given.
std::string ResolveAssetArgument(const std::string& path);

/// ResolveAssetArgument as a CLI11 transform: `add_option(...)->transform(AssetArgument())`.
CLI::Validator AssetArgument();

}  // namespace kitchensim::cli
