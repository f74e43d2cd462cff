#include "perception/audio/sound_features.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kitchensim::perception {

std::vector<std::string> SoundFeatures::FeatureNames() {
  return {"log10_flatness",       "log10_tonality", "log10_duration_s", "log10_attack_s",
          "decay_rate_db_per_ms", "decay_fit_r2",   "periodicity",      "log2_onset_count"};
}

std::vector<double> SoundFeatures::AsVector() const {
  // small offsets keep the logarithms finite; they are below what a frame can resolve
  return {std::log10(std::max(flatness, 1e-6)),
          std::log10(std::max(tonality, 1e-6)),
          std::log10(duration_s + 0.008),
          std::log10(attack_s + 0.008),
          std::clamp(decay_rate_db_per_s, -2000.0, 500.0) / 1000.0,
          decay_fit_r2,
          periodicity,
          std::log2(static_cast<double>(std::max(onset_count, 1)))};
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
