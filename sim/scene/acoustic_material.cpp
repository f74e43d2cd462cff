#include "sim/scene/acoustic_material.h"

#include <array>
#include <utility>

namespace kitchensim::sim {
namespace {

constexpr std::array<std::pair<AcousticMaterial, std::string_view>, 8> kNames = {{
    {AcousticMaterial::kNone, "none"},
    {AcousticMaterial::kWood, "wood"},
    {AcousticMaterial::kCeramic, "ceramic"},
    {AcousticMaterial::kMetal, "metal"},
    {AcousticMaterial::kGlass, "glass"},
    {AcousticMaterial::kPlastic, "plastic"},
    {AcousticMaterial::kCardboard, "cardboard"},
    {AcousticMaterial::kStone, "stone"},
}};

}  // namespace

std::optional<AcousticMaterial> AcousticMaterialFromName(std::string_view name) {
  for (const auto& [material, text] : kNames) {
    if (text == name) return material;
  }
  return std::nullopt;
}

std::string_view AcousticMaterialName(AcousticMaterial material) {
  for (const auto& [m, text] : kNames) {
    if (m == material) return text;
  }
  return "none";
}

std::vector<std::string> AcousticMaterialNames() {
  std::vector<std::string> names;
  for (const auto& entry : kNames) names.emplace_back(entry.second);
  return names;
}

}  // namespace kitchensim::sim
