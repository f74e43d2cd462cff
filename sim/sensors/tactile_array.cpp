#include "sim/sensors/tactile_array.h"

#include <algorithm>
#include <cmath>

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
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  for (int i = 0; i < spec.columns; ++i) {
    const double lo_x = x0 + i * spec.pitch_m;
    for (int j = 0; j < spec.rows; ++j) {
      const double lo_y = y0 + j * spec.pitch_m;
      double f = 0.0;
      for (const PadContact& c : contacts) {
        f += c.normal_force_N * Share(c.p_P.x(), spec.spread_m, lo_x, lo_x + spec.pitch_m) *
             Share(c.p_P.y(), spec.spread_m, lo_y, lo_y + spec.pitch_m);
      }
      f = std::max(0.0, f + noise.Normal(0.0, spec.noise_N));
      out.total_N += f;
      weighted += f * Eigen::Vector2d(lo_x + 0.5 * spec.pitch_m, lo_y + 0.5 * spec.pitch_m);
    }
  }
  if (out.total_N >= spec.min_force_N) out.centre_P = weighted / out.total_N;
  return out;
}

}  // namespace kitchensim::sim
