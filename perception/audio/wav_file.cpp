#include "perception/audio/wav_file.h"

#include <sndfile.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/message_text.h"

namespace kitchensim::perception {
namespace {

struct SndfileCloser {
  void operator()(SNDFILE* file) const { sf_close(file); }
};
using SndfilePtr = std::unique_ptr<SNDFILE, SndfileCloser>;

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& message) {
  throw InputError(path.string(), 0, "", message);
}

// libsndfile accepts a truncated file and reports the frames that are really there; the header's
// promise is only visible in its log, where it notes the mismatch. A recording cut short is a
// damaged input, so it is refused rather than read silently short.
bool LogSaysTruncated(SNDFILE* file) {
  char log[4096] = {};
  sf_command(file, SFC_GET_LOG_INFO, log, sizeof(log));
  const std::string text(log);
  return text.find("truncated") != std::string::npos || text.find("should be") != std::string::npos;
}

// A WAV file starts with a RIFF (little-endian), RIFX (big-endian) or RF64 (64-bit) chunk of
// form type WAVE. Checked here so that libsndfile, which sniffs dozens of formats, is only
// handed what the user could have meant.
void CheckRiffHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot read the file");
  char header[12] = {};
  in.read(header, sizeof(header));
  if (in.gcount() == 0) Fail(path, "expected a WAV file, found an empty file");
  const std::string riff(header, 4), wave(header + 8, 4);
  if (in.gcount() < 12 || (riff != "RIFF" && riff != "RIFX" && riff != "RF64") || wave != "WAVE") {
    throw InputError(path.string(), 0, "header",
                     "expected a WAV file (RIFF, RIFX or RF64 with form type WAVE), found a file "
                     "starting with " +
                         QuoteInput(std::string_view(header, in.gcount()), 12));
  }
}

// libsndfile's own texts ("SF_INFO struct incomplete") speak of its API, not of the file.
std::string OpenFailure(int code) {
  switch (code) {
    case SF_ERR_SYSTEM:
      return "cannot read the file";
    case SF_ERR_UNSUPPORTED_ENCODING:
      return "unsupported sample encoding (kitchensim reads 8, 16, 24 and 32-bit PCM and 32 and "
             "64-bit float)";
    default:
      return "the WAV header is malformed or describes a layout libsndfile cannot read";
  }
}

// Far above any microphone array and any rate a recording uses; beyond them a malformed header
// would make us allocate gigabytes.
constexpr int kMaxChannels = 256;
constexpr int kMaxSampleRateHz = 768000;
constexpr sf_count_t kMaxSamples = sf_count_t{1} << 28;  // 1 GiB of float samples

// libsndfile gives a WAVE_FORMAT_EXTENSIBLE file of 1, 2, 4, 6 or 8 channels the speaker
// positions of mono, stereo, quad, 5.1 or 7.1 (and has no command to ask otherwise, short of
// marking the file Ambisonic). A microphone array's channels are no speakers: dwChannelMask 0,
// as array recorders write it, is set in the fmt chunk afterwards.
void ClearChannelMask(const std::filesystem::path& file, const std::filesystem::path& target) {
  std::fstream wav(file, std::ios::in | std::ios::out | std::ios::binary);
  char riff[12];
  if (!wav.read(riff, sizeof(riff)) || std::memcmp(riff, "RIFF", 4) != 0) {
    throw OutputError(target, "libsndfile wrote no RIFF header");
  }
  for (;;) {
    char header[8];
    if (!wav.read(header, sizeof(header))) throw OutputError(target, "no fmt chunk written");
    std::uint32_t size = 0;
    std::memcpy(&size, header + 4, 4);  // little-endian, as RIFF is and x86 and ARM are
    if (std::memcmp(header, "fmt ", 4) != 0) {
      wav.seekg(size + (size & 1), std::ios::cur);
      continue;
    }
    // WAVEFORMATEXTENSIBLE: the channel mask follows 20 bytes into the chunk
    constexpr std::uint32_t kMaskOffset = 20;
    if (size < kMaskOffset + 4) throw OutputError(target, "fmt chunk too short for a mask");
    const std::streamoff mask = wav.tellg() + static_cast<std::streamoff>(kMaskOffset);
    wav.seekp(mask);
    const char zero[4] = {0, 0, 0, 0};
    if (!wav.write(zero, sizeof(zero)).flush()) throw OutputError(target, "cannot set the mask");
    return;
  }
}

}  // namespace

MultichannelAudio ReadWav(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) Fail(path, "cannot open the file: it does not exist");
  if (std::filesystem::is_directory(path, ec)) Fail(path, "expected a WAV file, found a folder");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > limits::kMaxAudioBytes) {
    throw InputError(path.string(), 0, "size",
                     "the file holds " + FormatNumber(static_cast<double>(bytes) / (1 << 20)) +
                         " MiB; a WAV file may hold at most " +
                         std::to_string(limits::kMaxAudioBytes >> 20) + " MiB");
  }
  CheckRiffHeader(path);
  SF_INFO info{};
  SndfilePtr file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) Fail(path, OpenFailure(sf_error(nullptr)));
  const int major = info.format & SF_FORMAT_TYPEMASK;
  if (major != SF_FORMAT_WAV && major != SF_FORMAT_WAVEX && major != SF_FORMAT_RF64) {
    Fail(path, "expected a WAV file, found another audio format");
  }
  if (info.frames <= 0 || info.channels <= 0) Fail(path, "expected samples, found none");
  if (info.channels > kMaxChannels) {
    throw InputError(path.string(), 0, "channels",
                     "expected at most " + std::to_string(kMaxChannels) + " channels, found " +
                         std::to_string(info.channels));
  }
  if (info.samplerate < 1 || info.samplerate > kMaxSampleRateHz) {
    throw InputError(path.string(), 0, "sample_rate",
                     "expected a sample rate in [1, " + std::to_string(kMaxSampleRateHz) +
                         "] Hz, found " + std::to_string(info.samplerate) + " Hz");
  }
  if (info.frames > kMaxSamples / info.channels) {
    throw InputError(path.string(), 0, "frames",
                     "expected at most " + std::to_string(kMaxSamples) + " samples, found " +
                         std::to_string(info.frames) + " frames of " +
                         std::to_string(info.channels) + " channels");
  }
  if (LogSaysTruncated(file.get())) {
    Fail(path, "the file is truncated: its header promises more samples than it holds");
  }
  std::vector<float> interleaved(static_cast<std::size_t>(info.frames * info.channels));
  const sf_count_t read = sf_readf_float(file.get(), interleaved.data(), info.frames);
  if (read != info.frames) {
    Fail(path, "the file is truncated: expected " + std::to_string(info.frames) + " frames, read " +
                   std::to_string(read));
  }
  MultichannelAudio audio(info.channels, info.frames, static_cast<double>(info.samplerate));
  for (int c = 0; c < info.channels; ++c) {
    float* channel = audio.Channel(c);
    for (sf_count_t n = 0; n < info.frames; ++n) channel[n] = interleaved[n * info.channels + c];
  }
  return audio;
}

void WriteWav(const std::filesystem::path& path, const MultichannelAudio& audio,
              const WavWriteOptions& options) {
  if (audio.channels <= 0 || audio.frames <= 0) {
    throw InputError(path.string(), 0, "", "cannot write a WAV file without samples");
  }
  if (audio.samples.size() != static_cast<std::size_t>(audio.channels * audio.frames)) {
    throw std::logic_error("WriteWav: buffer size does not match channels x frames");
  }
  const int rate = static_cast<int>(audio.sample_rate_hz + 0.5);
  if (rate <= 0 || std::abs(rate - audio.sample_rate_hz) > 1e-9) {
    throw InputError(path.string(), 0, "sample_rate_hz",
                     "a WAV file needs a positive whole sample rate, found " +
                         FormatNumber(audio.sample_rate_hz) + " Hz");
  }
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = audio.channels;
  info.format = (options.extensible ? SF_FORMAT_WAVEX : SF_FORMAT_WAV) |
                (options.format == WavSampleFormat::kPcm16 ? SF_FORMAT_PCM_16 : SF_FORMAT_FLOAT);

  AtomicFile out(path);
  {
    SndfilePtr file(sf_open(out.temporary_path().c_str(), SFM_WRITE, &info));
    if (!file) throw OutputError(path, sf_strerror(nullptr));
    // without clipping, libsndfile wraps out-of-range floats around in integer formats
    sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
    std::vector<float> interleaved(audio.samples.size());
    for (int c = 0; c < audio.channels; ++c) {
      const float* channel = audio.Channel(c);
      for (std::int64_t n = 0; n < audio.frames; ++n) {
        interleaved[n * audio.channels + c] = channel[n];
      }
    }
    const sf_count_t written = sf_writef_float(file.get(), interleaved.data(), audio.frames);
    if (written != audio.frames) throw OutputError(path, sf_strerror(file.get()));
    sf_write_sync(file.get());
  }
  if (options.extensible) ClearChannelMask(out.temporary_path(), path);
  out.Commit();
}

}  // namespace kitchensim::perception
