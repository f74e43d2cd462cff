#include "perception/audio/wav_file.h"

#include <gtest/gtest.h>
#include <sndfile.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "tests/input_error_of.h"

namespace kitchensim::perception {
namespace {

std::filesystem::path Temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("kitchensim_wav_" + name);
}

MultichannelAudio Sweep(int channels, std::int64_t frames, bool pcm_exact) {
  MultichannelAudio audio(channels, frames, 16000.0);
  for (int c = 0; c < channels; ++c) {
    for (std::int64_t n = 0; n < frames; ++n) {
      const double v = 0.8 * std::sin(0.01 * n * (c + 1)) * std::cos(0.0003 * n);
      // PCM holds multiples of 1/32768 exactly; such values must come back bit for bit
      audio.Channel(c)[n] =
          pcm_exact ? static_cast<float>(std::round(v * 32768.0) / 32768.0) : static_cast<float>(v);
    }
  }
  return audio;
}

TEST(WavFileTest, FloatWritesAndReadsBackIdentically) {
  for (bool extensible : {true, false}) {
    const auto path = Temp(extensible ? "float_ext.wav" : "float.wav");
    const MultichannelAudio audio = Sweep(8, 4000, false);
    WriteWav(path, audio, {WavSampleFormat::kFloat32, extensible});
    const MultichannelAudio back = ReadWav(path);
    EXPECT_EQ(back.channels, 8);
    EXPECT_EQ(back.frames, 4000);
    EXPECT_EQ(back.sample_rate_hz, 16000.0);
    EXPECT_EQ(back.samples, audio.samples);
    for (const auto& e : std::filesystem::directory_iterator(path.parent_path())) {
      EXPECT_EQ(e.path().filename().string().find(".kitchensim_wav_float"), std::string::npos)
          << "a temporary file is left: " << e.path();
    }
  }
}

TEST(WavFileTest, Pcm16WritesAndReadsBackIdenticallyAndIsExtensible) {
  const auto path = Temp("pcm16.wav");
  const MultichannelAudio audio = Sweep(6, 3000, true);
  WriteWav(path, audio, {WavSampleFormat::kPcm16, true});
  EXPECT_EQ(ReadWav(path).samples, audio.samples);
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  ASSERT_NE(file, nullptr);
  EXPECT_EQ(info.format & SF_FORMAT_TYPEMASK, SF_FORMAT_WAVEX);
  EXPECT_EQ(info.format & SF_FORMAT_SUBMASK, SF_FORMAT_PCM_16);
  sf_close(file);
}

// The dwChannelMask of a WAVE_FORMAT_EXTENSIBLE file's fmt chunk (RIFF header 12 bytes, fmt
// chunk header 8, then 20 bytes of fields before the mask).
std::uint32_t ChannelMask(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char bytes[44] = {};
  in.read(bytes, sizeof(bytes));
  EXPECT_EQ(std::string(bytes + 12, 4), "fmt ");
  const auto tag = static_cast<unsigned char>(bytes[20]) | static_cast<unsigned char>(bytes[21])
                                                               << 8;
  EXPECT_EQ(tag, 0xFFFE) << "WAVE_FORMAT_EXTENSIBLE";
  std::uint32_t mask = 0;
  for (int k = 3; k >= 0; --k) mask = mask << 8 | static_cast<unsigned char>(bytes[40 + k]);
  return mask;
}

TEST(WavFileTest, AnArraysChannelsHaveNoSpeakerPositions) {
  // libsndfile would mark 4 channels quad (0x33) and 8 channels 7.1 (0xFF): a microphone array
  // recording is neither; readers that map channels to speakers must leave them alone
  for (const int channels : {2, 4, 8}) {
    const auto path = Temp("mask" + std::to_string(channels) + ".wav");
    const MultichannelAudio audio = Sweep(channels, 1000, true);
    for (const WavSampleFormat format : {WavSampleFormat::kPcm16, WavSampleFormat::kFloat32}) {
      WriteWav(path, audio, {format, true});
      EXPECT_EQ(ChannelMask(path), 0u) << channels << " channels";
      EXPECT_EQ(ReadWav(path).samples, audio.samples) << "still a file libsndfile reads";
    }
  }
}

TEST(WavFileTest, EmptyTruncatedAndForeignFilesAreInputErrors) {
  const auto empty = Temp("empty.wav");
  std::ofstream(empty).close();
  EXPECT_THROW(ReadWav(empty), InputError);
  EXPECT_THROW(ReadWav(Temp("does_not_exist.wav")), InputError);

  const auto text = Temp("text.wav");
  std::ofstream(text) << "this is not a wav file at all, just some text\n";
  EXPECT_THROW(ReadWav(text), InputError);

  // a valid file cut in the middle of its samples
  const auto whole = Temp("whole.wav");
  WriteWav(whole, Sweep(4, 2000, false));
  const auto truncated = Temp("truncated.wav");
  std::filesystem::copy_file(whole, truncated, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(whole) / 2);
  try {
    ReadWav(truncated);
    FAIL() << "a truncated file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  // only the header
  const auto header_only = Temp("header_only.wav");
  std::filesystem::copy_file(whole, header_only, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(header_only, 60);
  EXPECT_THROW(ReadWav(header_only), InputError);
}

// The error for `bytes` written as a .wav file.
InputError ReadError(const std::string& name, const std::string& bytes) {
  const auto path = Temp(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return testing_support::InputErrorOf([&] { ReadWav(path); });
}

TEST(WavFileTest, ErrorsSayWhatIsWrongWithTheFileInItsTerms) {
  // not a WAV file: the first bytes, escaped, never libsndfile's "SF_INFO struct incomplete"
  const InputError raw = ReadError("raw.wav", std::string("\x7f\x45LF\x02\x01\x01\0\0\0\0\0", 12));
  EXPECT_EQ(raw.line(), 0);
  EXPECT_EQ(raw.key(), "header");
  EXPECT_NE(raw.message().find("found a file starting with '\\x7fELF\\x02\\x01\\x01"),
            std::string::npos)
      << raw.what();
  // a RIFF/WAVE header followed by garbage
  const InputError garbage =
      ReadError("garbage.wav", std::string("RIFF\x24\0\0\0WAVEjunk\xff\xff\xff\xff", 20));
  EXPECT_EQ(garbage.message().find("SF_"), std::string::npos) << garbage.what();
  EXPECT_NE(std::string(garbage.what()).find("garbage.wav: "), std::string::npos);
}

TEST(WavFileTest, WritingNothingIsAnInputError) {
  EXPECT_THROW(WriteWav(Temp("nothing.wav"), MultichannelAudio{}), InputError);
}

}  // namespace
}  // namespace kitchensim::perception
