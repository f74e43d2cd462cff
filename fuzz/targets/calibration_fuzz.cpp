// Camera calibration files through OpenCV's FileStorage (perception/vision/calibration_file.cpp),
// read as a single camera and as a stereo pair.

#include "fuzz/fuzz_support.h"
#include "perception/vision/calibration_file.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fuzz::WriteInput("calibration.yml", fuzz::AsText(data, size));
  fuzz::ExpectOnlyInputErrors([&] { perception::LoadCameraModel(path); });
  fuzz::ExpectOnlyInputErrors([&] { perception::LoadStereoCameraModel(path); });
  return 0;
}
