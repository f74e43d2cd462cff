#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kitchensim::sim {

/// The q-quantile of `values` (q in [0, 1]), interpolating linearly between order statistics;
/// 0 for no values.
double Percentile(std::vector<double> values, double q);

/// Direction errors of the full pipeline (onset detection, SRP-PHAT) on random falling-prop
/// impacts, for the localisation tests and their acceptance runs.
struct LocalizationErrors {
  std::vector<double> azimuth_deg, elevation_deg, angle_deg;
  int missed = 0;  ///< events the detector did not find; they count as 180 degree errors
  double MedianAzimuthDeg() const;
  double MedianElevationDeg() const;
  double AnglePercentileDeg(double q) const;
  double MedianAngleDeg() const { return AnglePercentileDeg(0.5); }
  std::string Summary() const;
};

/// `count` impacts cycling through the seven materials, drawn by RenderRandomSoundEvent() from
/// `seed`, at `snr_db`, in the standard kitchen with every wall's absorption set to
/// `wall_absorption` and order-2 reflections.
LocalizationErrors MeasureImpactLocalization(int count, double snr_db, double wall_absorption,
                                             std::uint64_t seed);

}  // namespace kitchensim::sim
