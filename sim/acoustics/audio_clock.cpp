#include "sim/acoustics/audio_clock.h"

#include <cmath>
#include <stdexcept>

namespace kitchensim::sim {

AudioClock::AudioClock(const perception::MicrophoneArray& array, double block_s)
    : array_(array), block_s_(block_s) {
  if (!(block_s > 0)) throw std::invalid_argument("AudioClock: positive block length");
}

double AudioClock::next_block_time_s(const AcousticScene& scene) const {
  const double rate = scene.config().sample_rate_hz;
  const auto samples = static_cast<std::int64_t>(std::lround(block_s_ * rate));
  return static_cast<double>(next_block_ * samples) / rate;
}

std::vector<perception::MultichannelAudio> AudioClock::AdvanceTo(AcousticScene& scene, double t_s,
                                                                 const Eigen::Isometry3d& X_WM) {
  const double rate = scene.config().sample_rate_hz;
  const auto samples = static_cast<int>(std::lround(block_s_ * rate));
  std::vector<Eigen::Vector3d> p_WMic;
  for (const auto& p_MMic : array_.p_MMic) p_WMic.push_back(X_WM * p_MMic);
  std::vector<perception::MultichannelAudio> blocks;
  // a block is due once its last sample's time has passed (a nanosecond of slack for rounding)
  while (static_cast<double>((next_block_ + 1) * samples) / rate <= t_s + 1e-9) {
    blocks.push_back(
        scene.Render(static_cast<double>(next_block_ * samples) / rate, samples, p_WMic));
    ++next_block_;
  }
  return blocks;
}

void AudioRecorder::Append(const perception::MultichannelAudio& block) {
  if (channels_.empty()) {
    channels_.resize(block.channels);
    sample_rate_hz_ = block.sample_rate_hz;
  }
  if (static_cast<int>(channels_.size()) != block.channels ||
      sample_rate_hz_ != block.sample_rate_hz) {
    throw std::invalid_argument("AudioRecorder: channel count or rate mismatch");
  }
  for (int c = 0; c < block.channels; ++c) {
    channels_[c].insert(channels_[c].end(), block.Channel(c), block.Channel(c) + block.frames);
  }
}

perception::MultichannelAudio AudioRecorder::Recording() const {
  if (channels_.empty()) return {};
  perception::MultichannelAudio out(static_cast<int>(channels_.size()),
                                    static_cast<std::int64_t>(channels_[0].size()),
                                    sample_rate_hz_);
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    std::copy(channels_[c].begin(), channels_[c].end(), out.Channel(static_cast<int>(c)));
  }
  return out;
}

}  // namespace kitchensim::sim
