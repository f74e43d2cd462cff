// Meshes through assimp (sim/scene/mesh_loader.cpp): the first byte picks the file type, the rest
// is the file.

#include "fuzz/fuzz_support.h"
#include "sim/scene/mesh_loader.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kTypes[] = {".obj", ".stl", ".ply", ".dae", ".gltf", ".glb"};
  const std::string name = std::string("mesh") + kTypes[data[0] % 6];
  const auto path = fuzz::WriteInput(name, fuzz::AsText(data + 1, size - 1));
  fuzz::ExpectOnlyInputErrors([&] { sim::LoadMesh(path); });
  fuzz::ExpectOnlyInputErrors([&] { sim::LoadMeshParts(path); });
  return 0;
}
