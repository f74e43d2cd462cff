#include "perception/audio/gcc_phat.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>

namespace kitchensim::perception {

GccPhat::GccPhat(int segment_length, double sample_rate_hz, Options options)
    : segment_length_(segment_length), sample_rate_hz_(sample_rate_hz) {
  if (segment_length <= 8 || sample_rate_hz <= 0) {
    throw std::invalid_argument("GccPhat: segment of more than 8 samples and a positive rate");
  }
  fft_size_ = cv::getOptimalDFTSize(2 * segment_length);
  const double bin_hz = sample_rate_hz / fft_size_;
  first_bin_ = std::max(1, static_cast<int>(std::ceil(options.min_frequency_hz / bin_hz)));
  end_bin_ =
      std::min(fft_size_ / 2, static_cast<int>(std::floor(options.max_frequency_hz / bin_hz)) + 1);
  if (end_bin_ <= first_bin_) throw std::invalid_argument("GccPhat: empty frequency band");
  window_.resize(segment_length);
  for (int n = 0; n < segment_length; ++n) {
    window_[n] = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * M_PI * (n + 0.5) / segment_length));
    window_energy_ += double(window_[n]) * window_[n];
  }
}

int GccPhat::PairIndex(int i, int j) const {
  if (i > j) std::swap(i, j);
  // pairs are listed row by row of the upper triangle
  return i * channel_count_ - i * (i + 1) / 2 + (j - i - 1);
}

void GccPhat::Compute(const std::vector<const float*>& channels, const NoiseSpectrum* noise) {
  const int count = static_cast<int>(channels.size());
  if (count < 2) throw std::invalid_argument("GccPhat: at least two channels");
  if (count != channel_count_) {
    channel_count_ = count;
    pairs_.clear();
    for (int i = 0; i < count; ++i) {
      for (int j = i + 1; j < count; ++j) pairs_.emplace_back(i, j);
    }
    cross_.assign(pairs_.size(), {});
  }
  weight_sum_.assign(pairs_.size(), 0.0);
  const int bins = end_bin_ - first_bin_;
  std::vector<std::vector<std::complex<double>>> spectra(count);
  cv::Mat padded(1, fft_size_, CV_32F);
  cv::Mat spectrum;
  for (int c = 0; c < count; ++c) {
    padded.setTo(0);
    float* row = padded.ptr<float>(0);
    for (int n = 0; n < segment_length_; ++n) row[n] = channels[c][n] * window_[n];
    cv::dft(padded, spectrum, cv::DFT_COMPLEX_OUTPUT);
    const cv::Vec2f* bins_ptr = spectrum.ptr<cv::Vec2f>(0);
    spectra[c].resize(bins);
    for (int k = 0; k < bins; ++k) {
      const cv::Vec2f& v = bins_ptr[first_bin_ + k];
      spectra[c][k] = {v[0], v[1]};
    }
  }
  // the noise's expected |X_k|^2 for this segment's window
  std::vector<double> noise_power(bins, 0.0);
  if (noise && noise->bin_hz > 0 && !noise->density.empty()) {
    const double bin_hz = sample_rate_hz_ / fft_size_;
    for (int k = 0; k < bins; ++k) {
      const auto i =
          static_cast<std::size_t>(std::lround((first_bin_ + k) * bin_hz / noise->bin_hz));
      noise_power[k] = noise->density[std::min(i, noise->density.size() - 1)] * window_energy_;
    }
  }
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto& a = spectra[pairs_[p].first];
    const auto& b = spectra[pairs_[p].second];
    auto& g = cross_[p];
    g.resize(bins);
    double weight_sum = 0.0;
    for (int k = 0; k < bins; ++k) {
      const std::complex<double> x = a[k] * std::conj(b[k]);
      const double magnitude = std::abs(x);
      // a bin without energy carries no phase information: it gets no weight
      double weight = magnitude > 1e-30 ? 1.0 : 0.0;
      // over-subtraction by 2, as in spectral subtraction: a single segment's noise power in a
      // bin scatters widely around its mean
      if (weight > 0 && noise_power[k] > 0) {
        weight = std::max(0.0, 1.0 - 2.0 * noise_power[k] / magnitude);
      }
      g[k] = weight > 0 ? x * (weight / magnitude) : std::complex<double>(0.0, 0.0);
      weight_sum += weight;
    }
    weight_sum_[p] = weight_sum;
  }
}

double GccPhat::Correlation(int pair, double tau_samples) const {
  const auto& g = cross_[pair];
  const double step = 2.0 * M_PI * tau_samples / fft_size_;
  const std::complex<double> w(std::cos(step), std::sin(step));
  std::complex<double> z(std::cos(step * first_bin_), std::sin(step * first_bin_));
  double sum = 0.0;
  for (const auto& value : g) {
    sum += value.real() * z.real() - value.imag() * z.imag();
    z *= w;
  }
  return weight_sum_[pair] > 0 ? sum / weight_sum_[pair] : 0.0;
}

double GccPhat::EstimateTdoaSamples(int pair, double max_lag_samples) const {
  constexpr double kStep = 1.0 / 16.0;
  const int steps = static_cast<int>(std::ceil(max_lag_samples / kStep));
  int best = -steps;
  double best_value = -1e300;
  std::vector<double> values(2 * steps + 1);
  for (int s = -steps; s <= steps; ++s) {
    values[s + steps] = Correlation(pair, s * kStep);
    if (values[s + steps] > best_value) {
      best_value = values[s + steps];
      best = s;
    }
  }
  double offset = 0.0;
  if (best > -steps && best < steps) {
    const double left = values[best - 1 + steps];
    const double right = values[best + 1 + steps];
    const double curvature = left - 2.0 * best_value + right;
    if (curvature < 0) offset = 0.5 * (left - right) / curvature;
  }
  return (best + offset) * kStep;
}

}  // namespace kitchensim::perception
