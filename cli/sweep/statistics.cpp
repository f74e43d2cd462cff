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

double WilcoxonSignedRankP(const std::vector<double>& differences) {
  std::vector<double> d;
  for (const double x : differences) {
    if (x != 0.0) d.push_back(x);
  }
  const auto n = static_cast<long>(d.size());
  if (n == 0) return 1.0;
  std::sort(d.begin(), d.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  // mean ranks over runs of equal |d|; W+ and the tie correction
  double w_plus = 0.0;
  double ties = 0.0;  // sum of t^3 - t
  for (long i = 0; i < n;) {
    long j = i;
    while (j + 1 < n && std::abs(d[j + 1]) == std::abs(d[i])) ++j;
    const double rank = 0.5 * static_cast<double>(i + j + 2);
    for (long k = i; k <= j; ++k) w_plus += d[k] > 0.0 ? rank : 0.0;
    const auto t = static_cast<double>(j - i + 1);
    ties += t * t * t - t;
    i = j + 1;
  }
  const double nd = static_cast<double>(n);
  const double mean = nd * (nd + 1.0) / 4.0;
  if (n <= kWilcoxonExactMaxPairs && ties == 0.0) {
    // ways[s]: the sign patterns whose positive ranks sum to s
    const long max_sum = n * (n + 1) / 2;
    std::vector<double> ways(static_cast<std::size_t>(max_sum + 1), 0.0);
    ways[0] = 1.0;
    for (long r = 1; r <= n; ++r) {
      for (long s = max_sum; s >= r; --s) ways[s] += ways[s - r];
    }
    // W+ is symmetric about its mean: the smaller tail is the one on the side of W+
    const auto w = static_cast<long>(std::lround(std::min(w_plus, 2.0 * mean - w_plus)));
    double tail = 0.0;
    for (long s = 0; s <= w; ++s) tail += ways[s];
    return std::min(1.0, 2.0 * tail * std::pow(0.5, nd));
  }
  const double variance = nd * (nd + 1.0) * (2.0 * nd + 1.0) / 24.0 - ties / 48.0;
  if (variance <= 0.0) return 1.0;
  const double z = std::max(0.0, std::abs(w_plus - mean) - 0.5) / std::sqrt(variance);
  return std::erfc(z / std::sqrt(2.0));
}

}  // namespace kitchensim::cli
