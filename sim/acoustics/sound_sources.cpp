#include "sim/acoustics/sound_sources.h"

#include <algorithm>
#include <cmath>

namespace kitchensim::sim {
namespace {

std::int64_t FirstSample(double time_s, double rate) {
  return static_cast<std::int64_t>(std::ceil(time_s * rate));
}

double RaisedCosineRamp(double t, double length, double ramp) {
  if (t < 0 || t > length) return 0.0;
  const double edge = std::min(t, length - t);
  return edge >= ramp ? 1.0 : 0.5 - 0.5 * std::cos(M_PI * edge / ramp);
}

// A first-order section: y = a y + (1 - a) x (low-pass) and its complement (high-pass).
struct OnePole {
  double a;
  double y = 0.0;
  OnePole(double corner_hz, double rate) : a(std::exp(-2.0 * M_PI * corner_hz / rate)) {}
  double LowPass(double x) { return y = a * y + (1.0 - a) * x; }
  double HighPass(double x) { return x - LowPass(x); }
};

}  // namespace

SourceSignal SynthesizeAlarm(const AlarmSource& alarm, double rate) {
  SourceSignal signal;
  signal.first_sample = FirstSample(alarm.start_time_s, rate);
  const double period = alarm.beep_s + alarm.gap_s;
  const double length = std::max(0, alarm.beep_count - 1) * period + alarm.beep_s;
  const auto count = static_cast<std::size_t>(std::ceil(length * rate)) + 1;
  signal.pressure_pa.resize(count);
  for (std::size_t n = 0; n < count; ++n) {
    const double t = (signal.first_sample + static_cast<std::int64_t>(n)) / rate;
    const double local = t - alarm.start_time_s;
    const double in_period = std::fmod(local, period);
    const double envelope = RaisedCosineRamp(in_period, alarm.beep_s, 0.005);
    const double phase = 2.0 * M_PI * alarm.frequency_hz * local;
    double tone = std::sin(phase);
    if (2.0 * alarm.frequency_hz < 0.45 * rate)
      tone += alarm.harmonic_fraction * std::sin(2 * phase);
    signal.pressure_pa[n] = static_cast<float>(alarm.amplitude_pa * envelope * tone);
  }
  return signal;
}

SourceSignal SynthesizeUnknown(const UnknownSource& source, double rate, RandomStream& random) {
  SourceSignal signal;
  signal.first_sample = FirstSample(source.start_time_s, rate);
  const auto count = static_cast<std::size_t>(std::ceil(source.duration_s * rate)) + 1;
  std::vector<double> envelope(count, 0.0);
  std::vector<double> noise(count);
  for (double& x : noise) x = random.Normal(0.0, 1.0);

  if (source.kind == UnknownSource::Kind::kClatter) {
    // bursts 30-150 ms apart, each a 2-10 ms exponential decay of high-passed noise
    double t = 0.0;
    while (t < source.duration_s) {
      const double decay = random.Uniform(0.002, 0.010);
      const double level = random.Uniform(0.3, 1.0);
      const auto start = static_cast<std::size_t>(t * rate);
      for (std::size_t n = start; n < count; ++n) {
        const double e = level * std::exp(-static_cast<double>(n - start) / (decay * rate));
        if (e < 1e-4) break;
        envelope[n] = std::max(envelope[n], e);
      }
      t += random.Uniform(0.03, 0.15);
    }
    OnePole high_pass(400.0, rate);
    for (std::size_t n = 0; n < count; ++n) {
      signal.pressure_pa.push_back(
          static_cast<float>(source.amplitude_pa * envelope[n] * high_pass.HighPass(noise[n])));
    }
    return signal;
  }

  // speech-like: syllables of 100-250 ms with raised-cosine envelopes, 20-120 ms apart
  double t = 0.0;
  while (t < source.duration_s) {
    const double length = random.Uniform(0.10, 0.25);
    const double level = random.Uniform(0.3, 1.0);
    const auto start = static_cast<std::size_t>(t * rate);
    const auto samples = static_cast<std::size_t>(length * rate);
    for (std::size_t i = 0; i < samples && start + i < count; ++i) {
      envelope[start + i] = level * (0.5 - 0.5 * std::cos(2.0 * M_PI * i / samples));
    }
    t += length + random.Uniform(0.02, 0.12);
  }
  OnePole high_pass(200.0, rate), low_pass_1(3500.0, rate), low_pass_2(3500.0, rate);
  // the band-pass loses about half the white noise's power; 2.0 brings the envelope back to
  // roughly the requested peak amplitude
  for (std::size_t n = 0; n < count; ++n) {
    const double band = low_pass_2.LowPass(low_pass_1.LowPass(high_pass.HighPass(noise[n])));
    signal.pressure_pa.push_back(
        static_cast<float>(2.0 * source.amplitude_pa * envelope[n] * band));
  }
  return signal;
}

NoiseSampler::NoiseSampler(RandomStream random) : random_(std::move(random)) {}

void NoiseSampler::Refill() {
  // four samples per draw, each a 16-bit quarter uniform on {0, ..., 65535}: mean 32767.5,
  // standard deviation sqrt((65536^2 - 1) / 12)
  const std::uint64_t bits = random_.engine()();
  const double scale = 1.0 / std::sqrt((65536.0 * 65536.0 - 1.0) / 12.0);
  for (int k = 0; k < 4; ++k) {
    spare_[k] = (static_cast<double>((bits >> (16 * k)) & 0xffff) - 32767.5) * scale;
  }
  spare_count_ = 4;
}

ColouredNoise::ColouredNoise(double corner_hz, double rate, RandomStream random)
    : a_(std::exp(-2.0 * M_PI * corner_hz / rate)), noise_(std::move(random)) {
  // y = a y + (1 - a) x has variance (1 - a) / (1 + a) for unit white x
  scale_ = std::sqrt((1.0 + a_) / (1.0 - a_));
}

void ColouredNoise::Generate(float* out, std::int64_t count, double rms) {
  for (std::int64_t n = 0; n < count; ++n) {
    state_ = a_ * state_ + (1.0 - a_) * noise_.Next();
    out[n] = static_cast<float>(rms * scale_ * state_);
  }
}

}  // namespace kitchensim::sim
