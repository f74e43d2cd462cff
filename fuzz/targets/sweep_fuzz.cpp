// The sweep spec: the sweep file with its parameter paths checked against the base scenario.

#include "cli/sweep/sweep_spec.h"
#include "fuzz/fuzz_support.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(fuzz::AsText(data, size));
  fuzz::ExpectOnlyInputErrors(
      [&] { cli::ParseSweepSpec(text, fuzz::WorkDir() / "input" / "sweep.yaml"); });
  return 0;
}
