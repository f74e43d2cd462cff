// WAV recordings through libsndfile (perception/audio/wav_file.cpp).

#include "fuzz/fuzz_support.h"
#include "perception/audio/wav_file.h"

using namespace kitchensim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fuzz::WriteInput("recording.wav", fuzz::AsText(data, size));
  fuzz::ExpectOnlyInputErrors([&] { perception::ReadWav(path); });
  return 0;
}
