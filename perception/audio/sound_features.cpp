#include "perception/audio/sound_features.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kitchensim::perception {

std::vector<std::string> SoundFeatures::FeatureNames() {
  return {"log10_flatness",       "log10_tonality", "log10_duration_s", "log10_attack_s",
          "decay_rate_db_per_ms", "decay_fit_r2",   "periodicity",      "log2_onset_count"};
}

namespace {

// the scalings of AsVector(): small offsets keep the logarithms finite (they are below what a
// frame can resolve); the decay rate in dB/ms, clamped to what a frame's level can show
double ScaledLog(double ratio) { return std::log10(std::max(ratio, 1e-6)); }
double ScaledTime(double time_s) { return std::log10(time_s + 0.008); }
double ScaledDecay(double db_per_s) { return std::clamp(db_per_s, -2000.0, 500.0) / 1000.0; }
double ScaledCount(int count) { return std::log2(static_cast<double>(std::max(count, 1))); }

}  // namespace

std::vector<double> SoundFeatures::AsVector() const {
  return {ScaledLog(flatness),
          ScaledLog(tonality),
          ScaledTime(duration_s),
          ScaledTime(attack_s),
          ScaledDecay(decay_rate_db_per_s),
          decay_fit_r2,
          periodicity,
          ScaledCount(onset_count)};
}

std::vector<std::string> EarlySoundFeatures::FeatureNames() {
  return {"log10_flatness",          "log10_tonality", "log10_attack_s",
          "decay_rate_db_per_100ms", "decay_fit_r2",   "log2_onset_count"};
}

std::vector<double> EarlySoundFeatures::AsVector() const {
  // the decay in dB per 100 ms, not per ms: within the window a ringing pot or glass falls by a
  // dB or two (10-50 dB/s) where a beep holds its level, a difference the whole event's scale
  // would put under the classifier's 0.05 floor on a feature's spread
  return {ScaledLog(flatness),  ScaledLog(tonality),
          ScaledTime(attack_s), 100.0 * ScaledDecay(decay_rate_db_per_s),
          decay_fit_r2,         ScaledCount(onset_count)};
}

EarlySoundFeatures ComputeEarlySoundFeatures(const std::vector<double>& level_db,
                                             const std::vector<double>& mean_power_spectrum,
                                             double hop_s, int onset_count, double window_s) {
  const SoundFeatures all = ComputeSoundFeatures(level_db, mean_power_spectrum, hop_s, onset_count);
  EarlySoundFeatures early;
  early.window_s = window_s;
  early.flatness = all.flatness;
  early.tonality = all.tonality;
  early.attack_s = all.attack_s;
  early.decay_rate_db_per_s = all.decay_rate_db_per_s;
  early.decay_fit_r2 = all.decay_fit_r2;
  early.onset_count = all.onset_count;
  return early;
}

SoundFeatures ComputeSoundFeatures(const std::vector<double>& level_db,
                                   const std::vector<double>& spectrum, double hop_s,
                                   int onset_count) {
  SoundFeatures f;
  f.onset_count = onset_count;
  const int frames = static_cast<int>(level_db.size());
  f.duration_s = frames * hop_s;

  // spectrum: flatness (geometric over arithmetic mean) and the strongest bin's share
  if (spectrum.size() >= 2) {
    double log_sum = 0.0, sum = 0.0, peak = 0.0;
    for (double p : spectrum) {
      const double v = std::max(p, 1e-30);
      log_sum += std::log(v);
      sum += v;
      peak = std::max(peak, v);
    }
    const double n = static_cast<double>(spectrum.size());
    f.flatness = std::exp(log_sum / n) / (sum / n);
    f.tonality = peak / sum;
  }
  if (frames == 0) return f;

  const int peak =
      static_cast<int>(std::max_element(level_db.begin(), level_db.end()) - level_db.begin());
  f.attack_s = peak * hop_s;

  // decay: least squares line through the level after the peak
  const int tail = frames - peak;
  if (tail >= 3) {
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (int i = peak; i < frames; ++i) {
      const double t = (i - peak) * hop_s;
      st += t;
      sy += level_db[i];
      stt += t * t;
      sty += t * level_db[i];
    }
    const double n = tail;
    const double denominator = n * stt - st * st;
    const double slope = denominator > 0 ? (n * sty - st * sy) / denominator : 0.0;
    const double intercept = (sy - slope * st) / n;
    double ss_res = 0, ss_tot = 0;
    const double mean = sy / n;
    for (int i = peak; i < frames; ++i) {
      const double t = (i - peak) * hop_s;
      ss_res += std::pow(level_db[i] - (intercept + slope * t), 2);
      ss_tot += std::pow(level_db[i] - mean, 2);
    }
    f.decay_rate_db_per_s = slope;
    f.decay_fit_r2 = ss_tot > 1e-12 ? std::clamp(1.0 - ss_res / ss_tot, 0.0, 1.0) : 0.0;
  }

  // periodicity of the envelope after removing its linear trend (a decay is not a period)
  const int min_lag = static_cast<int>(std::round(0.1 / hop_s));
  const int max_lag = std::min(static_cast<int>(std::round(0.8 / hop_s)), frames / 2);
  f.periodicity = 0.0;
  if (max_lag >= min_lag && frames >= 6) {
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (int i = 0; i < frames; ++i) {
      st += i;
      sy += level_db[i];
      stt += double(i) * i;
      sty += i * level_db[i];
    }
    const double n = frames;
    const double denominator = n * stt - st * st;
    const double slope = denominator > 0 ? (n * sty - st * sy) / denominator : 0.0;
    const double intercept = (sy - slope * st) / n;
    std::vector<double> x(frames);
    for (int i = 0; i < frames; ++i) x[i] = level_db[i] - (intercept + slope * i);
    double energy = 0.0;
    for (double v : x) energy += v * v;
    if (energy > 1e-9) {
      double best = -1.0;
      for (int lag = min_lag; lag <= max_lag; ++lag) {
        double c = 0.0;
        for (int i = 0; i + lag < frames; ++i) c += x[i] * x[i + lag];
        // unbiased in the number of overlapping frames, so long lags are not penalised
        best = std::max(best, c / energy * frames / (frames - lag));
      }
      f.periodicity = std::clamp(best, -1.0, 1.0);
    }
  }
  return f;
}

}  // namespace kitchensim::perception
