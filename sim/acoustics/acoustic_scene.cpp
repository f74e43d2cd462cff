#include "sim/acoustics/acoustic_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/acoustics/modal_model.h"

namespace kitchensim::sim {
namespace {

// background plane waves arrive from this far away: far enough that their wavefronts are plane
// over the array, near enough that the history kept for their delay stays short (0.15 s)
constexpr double kBackgroundDistance = 50.0;
// impacts are dropped once their envelope at 1 m is this far below the noise at a microphone
// (-20 dB: inaudible under the noise, and nothing the detector could see)
constexpr double kFloorFraction = 0.1;

double Sinc(double x) { return std::abs(x) < 1e-12 ? 1.0 : std::sin(M_PI * x) / (M_PI * x); }

// fractional delays are tabulated in steps of 1/256 sample (0.08 mm of path at 16 kHz): the
// filters cost no trigonometry per path and block
constexpr int kFilterSteps = 256;

}  // namespace

// A fractional-delay FIR filter tabulated over the fraction: for delay whole + frac, output n is
// sum_k s[n - whole - k] h_k(frac) over k in [-half + 1, half].
struct AcousticScene::DelayFilter {
  int taps = 2;
  int half = 1;
  std::vector<double> table;  ///< (kFilterSteps + 1) x taps, row i for frac = i / kFilterSteps
  template <typename Coefficient>
  DelayFilter(int filter_taps, Coefficient h) : taps(filter_taps), half(filter_taps / 2) {
    table.resize(static_cast<std::size_t>((kFilterSteps + 1) * taps));
    for (int i = 0; i <= kFilterSteps; ++i) {
      for (int k = -half + 1; k <= half; ++k) {
        table[i * taps + k + half - 1] = h(k, static_cast<double>(i) / kFilterSteps);
      }
    }
  }
  const double* Row(double frac) const {
    return table.data() + std::lround(frac * kFilterSteps) * taps;
  }
};

struct AcousticScene::DelayFilters {
  /// The direct sound: a Blackman-windowed sinc of the config's length, exact to well under a
  /// hundredth of a sample, since localisation lives on the direct sound's delays.
  DelayFilter direct;
  /// Reflections: cubic Lagrange interpolation (4 taps), within 0.1 dB up to 2 kHz and 1.1 dB
  /// at 4 kHz (16 kHz rate, worst fraction): reflections shape the sound's colour and energy,
  /// not the direction the array hears, and cost a quarter of the direct path.
  DelayFilter reflection;
  /// Background waves: linear interpolation, enough for noise low-passed at 1 kHz.
  DelayFilter background;
  explicit DelayFilters(int taps)
      : direct(taps,
               [taps](int k, double frac) {
                 const double x = k - frac;
                 const double window = 0.42 + 0.5 * std::cos(2.0 * M_PI * x / taps) +
                                       0.08 * std::cos(4.0 * M_PI * x / taps);
                 return Sinc(x) * window;
               }),
        reflection(4,
                   [](int k, double frac) {
                     double h = 1.0;
                     for (int j = -1; j <= 2; ++j) {
                       if (j != k) h *= (frac - j) / (k - j);
                     }
                     return h;
                   }),
        background(2, [](int k, double frac) { return k == 0 ? 1.0 - frac : frac; }) {}
};

struct AcousticScene::Voice {
  std::int64_t first_sample = 0;  ///< global index of signal[0]
  std::vector<float> signal;      ///< pressure at 1 m [Pa]
  std::vector<ImageSource> images;
  std::unique_ptr<ColouredNoise> noise;  ///< set for endless background waves
  double noise_rms = 0.0;
  std::int64_t end_sample() const {
    return first_sample + static_cast<std::int64_t>(signal.size());
  }
};

std::string SoundKindName(SoundSourceRecord::Kind kind) {
  switch (kind) {
    case SoundSourceRecord::Kind::kImpact:
      return "impact";
    case SoundSourceRecord::Kind::kAlarm:
      return "alarm";
    case SoundSourceRecord::Kind::kUnknown:
      return "unknown";
  }
  return "unknown";
}

double PascalFromDbSpl(double level_db_spl) {
  return level_db_spl < -100.0 ? 0.0 : 20e-6 * std::pow(10.0, level_db_spl / 20.0);
}

AcousticScene::AcousticScene(AcousticSceneConfig config, std::uint64_t episode_seed)
    : config_(std::move(config)),
      random_(RandomStream(episode_seed).Derive("acoustics")),
      self_noise_(random_.Derive("self_noise")),
      incoherent_random_(random_.Derive("background_incoherent")),
      filters_(std::make_unique<DelayFilters>(config_.fractional_delay_taps)) {
  if (config_.sample_rate_hz <= 0 || config_.speed_of_sound_mps <= 0 ||
      config_.reflection_order < 0 || config_.fractional_delay_taps < 4 ||
      config_.fractional_delay_taps > 64 || config_.fractional_delay_taps % 2 != 0 ||
      config_.background_coherence < 0 || config_.background_coherence > 1) {
    throw std::invalid_argument("AcousticScene: invalid configuration");
  }
  // the coherent part of the background: plane waves from fixed random directions
  const double background_rms = PascalFromDbSpl(config_.background_level_db_spl);
  if (background_rms > 0 && config_.background_coherence > 0 && config_.background_wave_count > 0) {
    RandomStream directions = random_.Derive("background_directions");
    const double wave_rms =
        background_rms * std::sqrt(config_.background_coherence / config_.background_wave_count);
    const Eigen::Vector3d centre = 0.5 * (config_.room.min_W + config_.room.max_W);
    for (int w = 0; w < config_.background_wave_count; ++w) {
      Eigen::Vector3d u(directions.Normal(0, 1), directions.Normal(0, 1), directions.Normal(0, 1));
      u.normalize();
      auto voice = std::make_unique<Voice>();
      voice->images.push_back({centre + kBackgroundDistance * u, 1.0, 0});
      voice->noise = std::make_unique<ColouredNoise>(
          1000.0, config_.sample_rate_hz,
          random_.Derive("background_wave").Derive(std::to_string(w)));
      // the renderer divides by the distance; the wave arrives at wave_rms
      voice->noise_rms = wave_rms * kBackgroundDistance;
      background_.push_back(std::move(voice));
    }
  }
}

AcousticScene::~AcousticScene() = default;
AcousticScene::AcousticScene(AcousticScene&&) noexcept = default;
AcousticScene& AcousticScene::operator=(AcousticScene&&) noexcept = default;

double AcousticScene::NoiseRms() const {
  const double b = PascalFromDbSpl(config_.background_level_db_spl);
  const double s = PascalFromDbSpl(config_.self_noise_db_spl);
  return std::sqrt(b * b + s * s);
}

int AcousticScene::active_voice_count() const { return static_cast<int>(voices_.size()); }

void AcousticScene::AddVoice(std::int64_t first_sample, std::vector<float> signal,
                             const Eigen::Vector3d& p_W, bool reflections) {
  auto voice = std::make_unique<Voice>();
  voice->first_sample = first_sample;
  voice->signal = std::move(signal);
  voice->images = ImageSources(config_.room, p_W, reflections ? config_.reflection_order : 0);
  // an open side of the room (absorption 1) sends nothing back: no need to render its images
  std::erase_if(voice->images, [](const ImageSource& image) { return image.gain <= 0.0; });
  voices_.push_back(std::move(voice));
}

void AcousticScene::AddImpact(const ImpactEvent& impact) {
  RandomStream random(
      DeriveSeed(random_.Derive("impact").seed(), static_cast<std::uint64_t>(impact_count_++)));
  ImpactSound sound = SynthesizeImpact(impact, config_.sample_rate_hz, kFloorFraction * NoiseRms(),
                                       config_.max_impact_duration_s, random);
  std::string label(AcousticMaterialName(impact.material_a));
  label += "/";
  label += AcousticMaterialName(impact.material_b);
  sources_.push_back({SoundSourceRecord::Kind::kImpact, label, impact.time_s,
                      (sound.first_sample + static_cast<double>(sound.pressure_pa.size())) /
                          config_.sample_rate_hz,
                      impact.p_W});
  AddVoice(sound.first_sample, std::move(sound.pressure_pa), impact.p_W, true);
}

void AcousticScene::AddAlarm(const AlarmSource& alarm) {
  SourceSignal signal = SynthesizeAlarm(alarm, config_.sample_rate_hz);
  ++source_count_;
  sources_.push_back({SoundSourceRecord::Kind::kAlarm, "alarm", alarm.start_time_s,
                      (signal.first_sample + static_cast<double>(signal.pressure_pa.size())) /
                          config_.sample_rate_hz,
                      alarm.p_W});
  AddVoice(signal.first_sample, std::move(signal.pressure_pa), alarm.p_W, true);
}

void AcousticScene::AddUnknown(const UnknownSource& source) {
  RandomStream random(
      DeriveSeed(random_.Derive("unknown").seed(), static_cast<std::uint64_t>(source_count_++)));
  SourceSignal signal = SynthesizeUnknown(source, config_.sample_rate_hz, random);
  sources_.push_back({SoundSourceRecord::Kind::kUnknown,
                      source.kind == UnknownSource::Kind::kClatter ? "clatter" : "speech",
                      source.start_time_s,
                      (signal.first_sample + static_cast<double>(signal.pressure_pa.size())) /
                          config_.sample_rate_hz,
                      source.p_W});
  AddVoice(signal.first_sample, std::move(signal.pressure_pa), source.p_W, true);
}

void AcousticScene::RenderVoice(Voice& voice, std::int64_t n0, int n_samples,
                                const std::vector<Eigen::Vector3d>& p_WMic,
                                perception::MultichannelAudio& out) {
  const double samples_per_m = config_.sample_rate_hz / config_.speed_of_sound_mps;
  std::vector<float> h(static_cast<std::size_t>(filters_->direct.taps));
  const std::int64_t signal_end = voice.end_sample();
  for (const ImageSource& image : voice.images) {
    const DelayFilter& filter = voice.noise        ? filters_->background
                                : image.order == 0 ? filters_->direct
                                                   : filters_->reflection;
    const int taps = filter.taps;
    const int half = filter.half;
    for (std::size_t m = 0; m < p_WMic.size(); ++m) {
      const double r = std::max((image.p_W - p_WMic[m]).norm(), 0.05);
      const double delay = r * samples_per_m;
      const auto whole = static_cast<std::int64_t>(std::floor(delay));
      // source samples this path needs: n0 - whole - k for k in [-half + 1, half], n in block
      const std::int64_t lo = n0 - whole - half;
      const std::int64_t hi = n0 + n_samples - whole + half;
      if (hi < voice.first_sample || lo >= signal_end) continue;
      const double gain = image.gain / r;
      const double* row = filter.Row(delay - static_cast<double>(whole));
      for (int j = 0; j < taps; ++j) h[j] = static_cast<float>(gain * row[j]);
      float* y = out.Channel(static_cast<int>(m));
      const float* s = voice.signal.data();
      const auto size = static_cast<std::int64_t>(voice.signal.size());
      // tap j reads s[base + n - j]: output n at delay whole + k, k = j - half + 1
      const std::int64_t base = n0 - whole - voice.first_sample + half - 1;
      if (lo >= voice.first_sample && hi < signal_end) {
        // the whole block reads inside the signal: one multiply-add sweep per tap, in Eigen's
        // SIMD (a per-sample dot product over the taps does not vectorise)
        Eigen::Map<Eigen::ArrayXf> out_block(y, n_samples);
        for (int j = 0; j < taps; ++j) {
          out_block += h[j] * Eigen::Map<const Eigen::ArrayXf>(s + (base - j), n_samples);
        }
      } else {
        for (int j = 0; j < taps; ++j) {
          const std::int64_t n_first = std::max<std::int64_t>(0, j - base);
          const std::int64_t n_end = std::min<std::int64_t>(n_samples, size - base + j);
          for (std::int64_t n = n_first; n < n_end; ++n) y[n] += h[j] * s[base + n - j];
        }
      }
    }
  }
}

perception::MultichannelAudio AcousticScene::Render(double t_start, int n_samples,
                                                    const std::vector<Eigen::Vector3d>& p_WMic) {
  const double rate = config_.sample_rate_hz;
  const auto n0 = static_cast<std::int64_t>(std::llround(t_start * rate));
  if (n0 < next_sample_) {
    throw std::logic_error("AcousticScene::Render: blocks must not overlap or go back in time");
  }
  if (n_samples <= 0 || p_WMic.empty()) {
    throw std::invalid_argument("AcousticScene::Render: samples and microphones");
  }
  next_sample_ = n0 + n_samples;
  const int mics = static_cast<int>(p_WMic.size());
  perception::MultichannelAudio out(mics, n_samples, rate);
  const int half = config_.fractional_delay_taps / 2;
  const double samples_per_m = rate / config_.speed_of_sound_mps;

  // background waves: extend each signal to the block's end, forget what no path needs
  for (auto& wave : background_) {
    const double max_r = [&] {
      double r = 0.0;
      for (const auto& p : p_WMic) r = std::max(r, (wave->images[0].p_W - p).norm());
      return r;
    }();
    const std::int64_t keep_from =
        n0 - static_cast<std::int64_t>(std::ceil(max_r * samples_per_m)) - 2 * half - 1;
    if (wave->signal.empty()) wave->first_sample = keep_from;
    const std::int64_t need_until = n0 + n_samples + half + 1;
    if (wave->end_sample() < need_until) {
      const std::int64_t extra = need_until - wave->end_sample();
      const std::size_t old = wave->signal.size();
      wave->signal.resize(old + extra);
      wave->noise->Generate(wave->signal.data() + old, extra, wave->noise_rms);
    }
    if (keep_from > wave->first_sample) {
      const std::int64_t drop = keep_from - wave->first_sample;
      wave->signal.erase(wave->signal.begin(), wave->signal.begin() + drop);
      wave->first_sample = keep_from;
    }
    RenderVoice(*wave, n0, n_samples, p_WMic, out);
  }

  // sources; a voice whose last sample has passed every microphone over every path is dropped
  for (auto& voice : voices_) RenderVoice(*voice, n0, n_samples, p_WMic, out);
  std::erase_if(voices_, [&](const std::unique_ptr<Voice>& voice) {
    double max_r = 0.0;
    for (const ImageSource& image : voice->images) {
      for (const auto& p : p_WMic) max_r = std::max(max_r, (image.p_W - p).norm());
    }
    return voice->end_sample() + static_cast<std::int64_t>(std::ceil(max_r * samples_per_m)) +
               half <
           next_sample_;
  });

  // incoherent background and self-noise, drawn sample after sample in channel order
  const double background_rms = PascalFromDbSpl(config_.background_level_db_spl);
  const double incoherent_rms = background_rms * std::sqrt(1.0 - config_.background_coherence);
  const double self_rms = PascalFromDbSpl(config_.self_noise_db_spl);
  if (incoherent_rms > 0) {
    if (incoherent_.size() != static_cast<std::size_t>(mics)) {
      incoherent_.clear();
      for (int m = 0; m < mics; ++m) {
        incoherent_.emplace_back(1000.0, rate, incoherent_random_.Derive(std::to_string(m)));
      }
    }
    std::vector<float> noise(n_samples);
    for (int m = 0; m < mics; ++m) {
      incoherent_[m].Generate(noise.data(), n_samples, incoherent_rms);
      float* y = out.Channel(m);
      for (int n = 0; n < n_samples; ++n) y[n] += noise[n];
    }
  }
  if (self_rms > 0) {
    for (int m = 0; m < mics; ++m) {
      float* y = out.Channel(m);
      for (int n = 0; n < n_samples; ++n) {
        y[n] += static_cast<float>(self_rms * self_noise_.Next());
      }
    }
  }
  return out;
}

}  // namespace kitchensim::sim
