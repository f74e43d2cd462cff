#include "cli/sweep/statistics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace kitchensim::cli {

Interval WilsonInterval(long successes, long n, double z) {
  assert(successes >= 0 && successes <= n);
  if (n == 0) return {0.0, 1.0};
  const double nd = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nd;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * nd)) / (1 + z2 / nd);
  const double half = z / (1 + z2 / nd) * std::sqrt(p * (1 - p) / nd + z2 / (4 * nd * nd));
  // at p = 0 (p = 1) the lower (upper) bound is exactly 0 (1); centre - half leaves a rounding
  // residue such as 2.78e-17 there, which a reader takes for a number
  const double lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = successes == n ? 1.0 : std::min(1.0, centre + half);
  return {lo, hi};
}

double Median(std::vector<double> values) {
  assert(!values.empty());
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

Interval BootstrapMedianInterval(const std::vector<double>& values, RandomStream& random,
                                 int resamples, double level) {
  assert(!values.empty() && resamples >= 1 && level > 0 && level < 1);
  const auto n = static_cast<std::int64_t>(values.size());
  std::vector<double> medians(static_cast<std::size_t>(resamples));
  std::vector<double> sample(values.size());
  for (double& m : medians) {
    for (double& s : sample) s = values[static_cast<std::size_t>(random.Integer(0, n - 1))];
    m = Median(sample);
  }
  std::sort(medians.begin(), medians.end());
  const double alpha = 1.0 - level;
  const auto last = static_cast<double>(resamples - 1);
  const auto lo = static_cast<std::size_t>(std::floor(alpha / 2 * last));
  const auto hi = static_cast<std::size_t>(std::ceil((1 - alpha / 2) * last));
  return {medians[lo], medians[hi]};
}

double McNemarP(long b, long c) {
  const long n = b + c;
  if (n == 0) return 1.0;
  if (n <= kMcNemarExactMaxPairs) {
    // two-sided exact: twice the smaller tail of Bin(n, 1/2), capped at 1
    const long k = std::min(b, c);
    double tail = 0.0;
    double coefficient = 1.0;  // C(n, i)
    for (long i = 0; i <= k; ++i) {
      tail += coefficient;
      coefficient = coefficient * static_cast<double>(n - i) / static_cast<double>(i + 1);
    }
    return std::min(1.0, 2.0 * tail * std::pow(0.5, static_cast<double>(n)));
  }
  const double d = std::abs(static_cast<double>(b - c)) - 1.0;
  const double chi2 = d * d / static_cast<double>(n);
  return std::erfc(std::sqrt(chi2 / 2.0));
}

}  // namespace kitchensim::cli
