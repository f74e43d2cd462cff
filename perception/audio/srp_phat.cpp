#include "perception/audio/srp_phat.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kitchensim::perception {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

double WrapAngle(double angle) {
  angle = std::remainder(angle, 2.0 * M_PI);
  return angle <= -M_PI ? angle + 2.0 * M_PI : angle;
}

}  // namespace

SrpPhatLocalizer::SrpPhatLocalizer(const MicrophoneArray& array, int segment_length,
                                   double sample_rate_hz, Options options)
    : array_(array),
      segment_length_(segment_length),
      sample_rate_hz_(sample_rate_hz),
      options_(std::move(options)),
      gcc_(segment_length, sample_rate_hz, options_.band) {
  const int mics = static_cast<int>(array_.p_MMic.size());
  if (mics < 2) throw std::invalid_argument("SrpPhatLocalizer: at least two microphones");
  max_lag_samples_ = array_.Aperture() / options_.speed_of_sound_mps * sample_rate_hz + 1.0;
  // an eighth of a sample: linear interpolation of the band-limited correlation between such
  // points errs by far less than the noise in the correlation itself
  table_step_ = 1.0 / 8.0;
  table_half_ = static_cast<int>(std::ceil(max_lag_samples_ / table_step_)) + 1;

  // the grid: azimuth in [-180, 180), elevation in [-90, 90]
  const double step = options_.grid_step_deg;
  for (double el = -90.0; el <= 90.0 + 1e-9; el += step) {
    for (double az = -180.0; az < 180.0 - 1e-9; az += step) {
      grid_azimuth_rad_.push_back(az * kDegToRad);
      grid_elevation_rad_.push_back(el * kDegToRad);
      grid_u_M_.push_back(DirectionFromAngles(az * kDegToRad, el * kDegToRad));
    }
  }
  const double samples_per_m = sample_rate_hz / options_.speed_of_sound_mps;
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < mics; ++i) {
    for (int j = i + 1; j < mics; ++j) pairs.emplace_back(i, j);
  }
  grid_lags_.resize(grid_u_M_.size() * pairs.size());
  for (std::size_t d = 0; d < grid_u_M_.size(); ++d) {
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const Eigen::Vector3d baseline =
          array_.p_MMic[pairs[p].first] - array_.p_MMic[pairs[p].second];
      // a plane wave from u reaches microphone i earlier by u . p_i / c
      grid_lags_[d * pairs.size() + p] =
          static_cast<float>(-grid_u_M_[d].dot(baseline) * samples_per_m);
    }
  }
}

double SrpPhatLocalizer::TableCorrelation(int pair, double tau_samples) const {
  const double x = tau_samples / table_step_ + table_half_;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, 2 * table_half_ - 1);
  const double f = std::clamp(x - i, 0.0, 1.0);
  const auto& table = tables_[pair];
  return table[i] + f * (table[i + 1] - table[i]);
}

double SrpPhatLocalizer::SteeredPower(const Eigen::Vector3d& u_M, double range_m) const {
  const double samples_per_m = sample_rate_hz_ / options_.speed_of_sound_mps;
  const Eigen::Vector3d p_MS = u_M * range_m;
  double sum = 0.0;
  for (int p = 0; p < gcc_.pair_count(); ++p) {
    const auto [i, j] = gcc_.Pair(p);
    double lag;
    if (std::isinf(range_m)) {
      lag = -u_M.dot(array_.p_MMic[i] - array_.p_MMic[j]) * samples_per_m;
    } else {
      lag = ((p_MS - array_.p_MMic[i]).norm() - (p_MS - array_.p_MMic[j]).norm()) * samples_per_m;
    }
    sum += TableCorrelation(p, lag);
  }
  return sum / gcc_.pair_count();
}

DirectionEstimate SrpPhatLocalizer::Localize(const std::vector<const float*>& channels,
                                             const NoiseSpectrum* noise) {
  if (channels.size() != array_.p_MMic.size()) {
    throw std::invalid_argument("SrpPhatLocalizer: one channel per microphone");
  }
  gcc_.Compute(channels, noise);
  const int pairs = gcc_.pair_count();

  // correlation tables on the fine lag grid
  tables_.assign(pairs, std::vector<float>(2 * table_half_ + 1));
  for (int p = 0; p < pairs; ++p) {
    for (int k = 0; k <= 2 * table_half_; ++k) {
      tables_[p][k] = static_cast<float>(gcc_.Correlation(p, (k - table_half_) * table_step_));
    }
  }

  // coarse grid
  const std::size_t directions = grid_u_M_.size();
  std::vector<double> power(directions);
  std::size_t best = 0;
  for (std::size_t d = 0; d < directions; ++d) {
    double sum = 0.0;
    const float* lags = &grid_lags_[d * pairs];
    for (int p = 0; p < pairs; ++p) sum += TableCorrelation(p, lags[p]);
    power[d] = sum / pairs;
    if (power[d] > power[best]) best = d;
  }

  // peak sharpness from the coarse map
  const double cos_exclusion = std::cos(options_.sharpness_exclusion_deg * kDegToRad);
  double second = -1e300;
  for (std::size_t d = 0; d < directions; ++d) {
    if (grid_u_M_[d].dot(grid_u_M_[best]) < cos_exclusion) second = std::max(second, power[d]);
  }
  std::vector<double> sorted = power;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double span = power[best] - median;
  DirectionEstimate estimate;
  estimate.peak_sharpness =
      span > 1e-12 ? std::clamp((power[best] - second) / span, 0.0, 1.0) : 0.0;

  // refinement: two local grids, each five steps either side of the previous best, per range
  std::vector<double> ranges = options_.focus_ranges_m;
  ranges.push_back(std::numeric_limits<double>::infinity());
  double best_power = -1e300;
  for (const double range : ranges) {
    double az = grid_azimuth_rad_[best];
    double el = grid_elevation_rad_[best];
    double value = SteeredPower(DirectionFromAngles(az, el), range);
    for (const double step_deg :
         {0.5 * options_.grid_step_deg, 0.2 * options_.grid_step_deg, options_.refine_step_deg}) {
      const double step = step_deg * kDegToRad;
      const double az0 = az, el0 = el;
      for (int a = -5; a <= 5; ++a) {
        for (int e = -5; e <= 5; ++e) {
          const double candidate_el = std::clamp(el0 + e * step, -M_PI / 2, M_PI / 2);
          const double candidate_az = az0 + a * step;
          const double v = SteeredPower(DirectionFromAngles(candidate_az, candidate_el), range);
          if (v > value) {
            value = v;
            az = candidate_az;
            el = candidate_el;
          }
        }
      }
    }
    if (value > best_power) {
      best_power = value;
      estimate.azimuth_rad = WrapAngle(az);
      estimate.elevation_rad = el;
      estimate.focus_range_m = range;
    }
  }
  estimate.u_M = DirectionFromAngles(estimate.azimuth_rad, estimate.elevation_rad);
  estimate.srp_peak = best_power;
  return estimate;
}

}  // namespace kitchensim::perception
