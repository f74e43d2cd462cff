#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "perception/audio/gcc_phat.h"
#include "perception/audio/microphone_array.h"

namespace kitchensim::perception {

/// A direction of arrival in the array frame M (x forward, y left, z up).
struct DirectionEstimate {
  double azimuth_rad = 0.0;                        ///< counter-clockwise from +x, in (-pi, pi]
  double elevation_rad = 0.0;                      ///< up from the x-y plane, in [-pi/2, pi/2]
  Eigen::Vector3d u_M = Eigen::Vector3d::UnitX();  ///< unit vector towards the source
  /// The steered response at the peak: mean PHAT correlation over all pairs, in [-1, 1];
  /// 1 for a noiseless point source in free field.
  double srp_peak = 0.0;
  /// How much the peak stands out of the SRP map, in [0, 1]:
  /// clamp((P1 - P2) / (P1 - Pmed), 0, 1) with P1 the peak, P2 the highest grid value farther
  /// than Options::sharpness_exclusion_deg from it and Pmed the median over the grid. 1: a single
  /// sharp peak; 0: a second peak as high as the first (ambiguous direction).
  double peak_sharpness = 0.0;
  /// The focus range [m] whose spherical-wave steering fitted best; infinity for a plane wave.
  /// A small array ranges poorly: this only removes the near-field bias from the direction.
  double focus_range_m = std::numeric_limits<double>::infinity();
};

/// Steered response power with phase transform (DiBiase, Silverman and Brandstein 2001) over an
/// azimuth x elevation grid in the array frame, then refinement on two finer local grids around
/// the best grid point, for a far-field plane wave and a few near-field focus ranges.
///
/// Built once per array and segment length (it precomputes the steering delays of the grid), then
/// called per event; not thread-safe (it keeps its scratch buffers).
class SrpPhatLocalizer {
 public:
  struct Options {
    double grid_step_deg = 2.0;    ///< coarse grid step in azimuth and elevation
    double refine_step_deg = 0.1;  ///< the finest refinement step
    double sharpness_exclusion_deg = 25.0;
    /// Near-field focus ranges tried in the refinement [m], besides the plane wave. The array sits
    /// on a robot head 0.5-3 m from what falls in its workspace, where a 0.16 m aperture sees
    /// wavefront curvature of a few tenths of a sample.
    std::vector<double> focus_ranges_m = {0.5, 0.75, 1.1, 1.6, 2.4};
    double speed_of_sound_mps = 343.0;
    GccPhat::Options band;
  };

  /// @param array microphone positions in M; @param segment_length samples per analysis segment.
  SrpPhatLocalizer(const MicrophoneArray& array, int segment_length, double sample_rate_hz,
                   Options options);
  SrpPhatLocalizer(const MicrophoneArray& array, int segment_length, double sample_rate_hz)
      : SrpPhatLocalizer(array, segment_length, sample_rate_hz, Options{}) {}

  /// The direction of the dominant source in one segment: `channels` holds one pointer per
  /// microphone (array order), each to segment_length samples.
  /// `noise`, when given, weights the frequency bins by their signal share (GccPhat::Compute()).
  DirectionEstimate Localize(const std::vector<const float*>& channels,
                             const NoiseSpectrum* noise = nullptr);

  /// The GCC-PHAT of the last Localize() call (per-pair TDOAs for diagnostics and tests).
  const GccPhat& gcc() const { return gcc_; }
  int segment_length() const { return segment_length_; }

 private:
  double SteeredPower(const Eigen::Vector3d& u_M, double range_m) const;
  double TableCorrelation(int pair, double tau_samples) const;

  MicrophoneArray array_;
  int segment_length_;
  double sample_rate_hz_;
  Options options_;
  GccPhat gcc_;
  double max_lag_samples_;
  double table_step_;
  int table_half_;
  std::vector<std::vector<float>> tables_;  ///< per pair, correlation on a fine lag grid
  std::vector<Eigen::Vector3d> grid_u_M_;
  std::vector<double> grid_azimuth_rad_, grid_elevation_rad_;
  std::vector<float> grid_lags_;  ///< [direction x pair] plane-wave lags in samples
};

}  // namespace kitchensim::perception
