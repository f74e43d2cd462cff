#include "sim/sensors/tactile_array.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kitchensim::sim {
namespace {

// The share of a unit Gaussian load at `centre` (1-sigma `spread`) that falls in [lo, hi].
double Share(double centre, double spread, double lo, double hi) {
  const double s = std::sqrt(2.0) * spread;
  return 0.5 * (std::erf((hi - centre) / s) - std::erf((lo - centre) / s));
}

}  // namespace

TactileReading ReadTactileArray(const TactileArraySpec& spec,
                                const std::vector<PadContact>& contacts, RandomStream& noise) {
  TactileReading out;
  if (contacts.empty()) return out;  // an untouched array reads its noise only: nothing
  const double x0 = -0.5 * spec.columns * spec.pitch_m;
  const double y0 = -0.5 * spec.rows * spec.pitch_m;
  // the spread is separable: each contact's share of a cell is its column's share times its
  // row's
  std::vector<double> column_share(contacts.size() * spec.columns);
  std::vector<double> row_share(contacts.size() * spec.rows);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    for (int i = 0; i < spec.columns; ++i) {
      const double lo = x0 + i * spec.pitch_m;
      column_share[c * spec.columns + i] =
          Share(contacts[c].p_P.x(), spec.spread_m, lo, lo + spec.pitch_m);
    }
    for (int j = 0; j < spec.rows; ++j) {
      const double lo = y0 + j * spec.pitch_m;
      row_share[c * spec.rows + j] =
          Share(contacts[c].p_P.y(), spec.spread_m, lo, lo + spec.pitch_m);
    }
  }
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  for (int i = 0; i < spec.columns; ++i) {
    for (int j = 0; j < spec.rows; ++j) {
      double f = 0.0;
      for (std::size_t c = 0; c < contacts.size(); ++c) {
        f += contacts[c].normal_force_N * column_share[c * spec.columns + i] *
             row_share[c * spec.rows + j];
      }
      f = std::max(0.0, f + noise.Normal(0.0, spec.noise_N));
      out.total_N += f;
      weighted += f * Eigen::Vector2d(x0 + i * spec.pitch_m + 0.5 * spec.pitch_m,
                                      y0 + j * spec.pitch_m + 0.5 * spec.pitch_m);
    }
  }
  if (out.total_N >= spec.min_force_N) out.centre_P = weighted / out.total_N;
  return out;
}

}  // namespace kitchensim::sim
