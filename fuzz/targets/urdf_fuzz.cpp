// The URDF reader: our XML outline and checks, then urdfdom (TinyXML2) on what passed them.

#include "common/robot_description.h"
#include "fuzz/fuzz_support.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fuzz::WriteInput("robot.urdf", fuzz::AsText(data, size));
  fuzz::ExpectOnlyInputErrors([&] { LoadRobotDescription(path, {fuzz::WorkDir() / "robots"}); });
  return 0;
}
