#pragma once

#include <filesystem>

#include "perception/audio/multichannel_audio.h"

namespace kitchensim::perception {

/// How samples are stored in a WAV file.
enum class WavSampleFormat {
  kPcm16,    ///< 16-bit integer PCM; values are clipped to [-1, 1) and quantised to 1/32768
  kFloat32,  ///< 32-bit IEEE float, stored exactly
};

struct WavWriteOptions {
  WavSampleFormat format = WavSampleFormat::kFloat32;
  /// WAVE_FORMAT_EXTENSIBLE header (libsndfile SF_FORMAT_WAVEX): what multichannel files need for
  /// most readers; plain WAVE_FORMAT_PCM/IEEE_FLOAT when false. Its channel mask is 0: no
  /// speaker positions, as for a microphone array's recording.
  bool extensible = true;
};

/// Reads a WAV file (PCM 8/16/24/32-bit or float, plain or WAVE_FORMAT_EXTENSIBLE) into full-scale
/// float samples in [-1, 1].
/// @throws InputError (file, line 0) when the file cannot be opened, is not a WAV file, holds no
///         samples, or is truncated (its data chunk promises more samples than the file holds).
MultichannelAudio ReadWav(const std::filesystem::path& path);

/// Writes `audio` through an AtomicFile. Samples are in full-scale units.
/// @throws InputError when `audio` is empty or inconsistent; OutputError when it cannot be
///         written.
void WriteWav(const std::filesystem::path& path, const MultichannelAudio& audio,
              const WavWriteOptions& options = {});

}  // namespace kitchensim::perception
