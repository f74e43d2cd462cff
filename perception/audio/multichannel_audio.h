#pragma once

#include <cassert>
#include <cstdint>
#include <vector>

namespace kitchensim::perception {

/// A block or a whole recording of multichannel audio as a plain buffer [channels x frames],
/// channel-major: sample n of channel c is samples[c * frames + n]. What the simulator renders,
/// what a WAV file holds and what perception consumes, so that the same pipeline runs on
/// simulated and on recorded sound. Units are the producer's (the simulator writes pascal; a
/// WAV file holds full-scale units); perception only uses ratios, so it does not care.
struct MultichannelAudio {
  double sample_rate_hz = 16000.0;
  int channels = 0;
  std::int64_t frames = 0;
  std::vector<float> samples;

  MultichannelAudio() = default;
  /// A zeroed buffer.
  MultichannelAudio(int channel_count, std::int64_t frame_count, double rate_hz)
      : sample_rate_hz(rate_hz),
        channels(channel_count),
        frames(frame_count),
        samples(static_cast<std::size_t>(channel_count * frame_count), 0.0f) {}

  float* Channel(int c) {
    assert(c >= 0 && c < channels);
    return samples.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(frames);
  }
  const float* Channel(int c) const {
    assert(c >= 0 && c < channels);
    return samples.data() + static_cast<std::size_t>(c) * static_cast<std::size_t>(frames);
  }
  double duration_s() const { return static_cast<double>(frames) / sample_rate_hz; }
};

}  // namespace kitchensim::perception
