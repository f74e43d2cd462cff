#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kitchensim::sim {

/// What a surface sounds like when struck. The scene names one per node; sim/acoustics maps
/// each to a modal model (mode frequencies, decays, amplitudes) and walls to absorption.
enum class AcousticMaterial {
  kNone,
  kWood,
  kCeramic,
  kMetal,
  kGlass,
  kPlastic,
  kCardboard,
  kStone
};

/// The material for a scene-file name (`wood`, `ceramic`, ...), or nothing if unknown.
std::optional<AcousticMaterial> AcousticMaterialFromName(std::string_view name);
std::string_view AcousticMaterialName(AcousticMaterial material);
/// Every scene-file name, for error messages.
std::vector<std::string> AcousticMaterialNames();

}  // namespace kitchensim::sim
