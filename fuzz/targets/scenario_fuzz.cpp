// The scenario loader: the scenario file, with the scene, robot, skills, nets and rule bases it
// names resolved against the shipped assets.

#include "cli/scenario.h"
#include "fuzz/fuzz_support.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sim::MeshCache meshes;
  const auto path = fuzz::WriteInput("scenario.yaml", fuzz::AsText(data, size));
  fuzz::ExpectOnlyInputErrors([&] { cli::LoadScenario(path, meshes); });
  return 0;
}
