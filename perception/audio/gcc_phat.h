#pragma once

#include <complex>
#include <vector>

#include "perception/audio/multichannel_audio.h"

namespace kitchensim::perception {

/// A noise power spectral density on a uniform frequency grid: density[k] at k * bin_hz, in
/// units of E|X(f)|^2 / sum(w^2) for a frame x windowed by w (so independent of the frame length).
struct NoiseSpectrum {
  double bin_hz = 0.0;
  std::vector<double> density;
};

/// Generalised cross-correlation with phase transform (Knapp and Carter 1976) for every pair of
/// channels of one analysis segment.
///
/// Convention: the time difference of arrival of pair (i, j) is tau_ij = t_i - t_j [s], the arrival
/// time at microphone i minus that at microphone j; the PHAT correlation of the pair peaks there.
/// Pairs are ordered (0,1), (0,2), ..., (0,n-1), (1,2), ... as PairIndex() gives.
class GccPhat {
 public:
  struct Options {
    double min_frequency_hz = 150.0;   ///< bins below are ignored (rumble, handling noise)
    double max_frequency_hz = 7500.0;  ///< bins above are ignored (clamped to Nyquist)
  };

  /// @param segment_length samples per channel of the segments passed to Compute() (> 8).
  /// @param sample_rate_hz the recording's sample rate.
  GccPhat(int segment_length, double sample_rate_hz, Options options);
  GccPhat(int segment_length, double sample_rate_hz)
      : GccPhat(segment_length, sample_rate_hz, {}) {}

  /// Computes the PHAT-weighted cross-spectra of every pair from `channels` pointers, each to
  /// segment_length samples. A Hann window tapers the segment; it is zero-padded to twice its
  /// length so that the correlation does not wrap around.
  ///
  /// With a noise spectrum, each bin is further weighted by its estimated share of signal,
  /// max(0, 1 - N_k / |X_i X_j|) (a Wiener-like mask): plain PHAT weights a bin that holds only
  /// noise as much as one that holds the source, which ruins the estimate for narrow-band sounds
  /// (a cardboard box rings below 1.5 kHz; above it there is only noise).
  void Compute(const std::vector<const float*>& channels, const NoiseSpectrum* noise = nullptr);

  /// The PHAT correlation of a pair at lag `tau_samples` (fractional; |tau| well below the
  /// segment length), evaluated exactly from the cross-spectrum (band-limited interpolation).
  /// Range about [-1, 1]: 1 for a noiseless pure delay.
  double Correlation(int pair, double tau_samples) const;

  /// The lag [samples] in [-max_lag_samples, max_lag_samples] that maximises the pair's
  /// correlation: a search at 1/16-sample steps refined by a parabola through the best three.
  double EstimateTdoaSamples(int pair, double max_lag_samples) const;

  int channel_count() const { return channel_count_; }
  int pair_count() const { return static_cast<int>(pairs_.size()); }
  /// The channels (i, j) of a pair.
  std::pair<int, int> Pair(int pair) const { return pairs_[pair]; }
  /// The index of pair (i, j), i < j.
  int PairIndex(int i, int j) const;
  int fft_size() const { return fft_size_; }
  double sample_rate_hz() const { return sample_rate_hz_; }
  /// First and one-past-last frequency bin used.
  int first_bin() const { return first_bin_; }
  int end_bin() const { return end_bin_; }
  /// The weighted cross-spectrum of a pair over [first_bin, end_bin).
  const std::vector<std::complex<double>>& CrossSpectrum(int pair) const { return cross_[pair]; }

 private:
  int segment_length_;
  int fft_size_;
  double sample_rate_hz_;
  int channel_count_ = 0;
  int first_bin_;
  int end_bin_;
  std::vector<float> window_;
  double window_energy_ = 0.0;      ///< sum of the squared window
  std::vector<double> weight_sum_;  ///< per pair, the sum of the bin weights
  std::vector<std::pair<int, int>> pairs_;
  std::vector<std::vector<std::complex<double>>> cross_;  ///< per pair, bins [first, end)
};

}  // namespace kitchensim::perception
