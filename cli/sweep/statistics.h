#pragma once

#include <vector>

#include "common/random.h"

namespace kitchensim::cli {

/// A two-sided confidence interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// z for a two-sided 95% interval of the standard normal.
inline constexpr double kZ95 = 1.959963984540054;

/// Wilson score interval of a binomial proportion successes / n (Wilson 1927); better than the
/// normal approximation near 0 and 1 and for small n. n = 0 gives [0, 1].
/// @pre 0 <= successes <= n.
Interval WilsonInterval(long successes, long n, double z = kZ95);

/// The median (mean of the two middle values for an even count). @pre values not empty.
double Median(std::vector<double> values);

/// Percentile bootstrap interval of the median: `resamples` resamples with replacement drawn
/// from `random` (so it is deterministic for a given stream), interval at `level`.
/// @pre values not empty, resamples >= 1, 0 < level < 1.
Interval BootstrapMedianInterval(const std::vector<double>& values, RandomStream& random,
                                 int resamples = 1000, double level = 0.95);

/// Discordant pair count up to which McNemarP uses the exact binomial test.
inline constexpr long kMcNemarExactMaxPairs = 25;

/// Two-sided p of McNemar's test for paired binary outcomes, from the discordant counts
/// b (first succeeded, second failed) and c (the reverse). Exact binomial (b ~ Bin(b + c, 1/2))
/// for b + c <= kMcNemarExactMaxPairs, else chi-square with 1 degree of freedom and Edwards'
/// continuity correction. b + c = 0 gives 1.
double McNemarP(long b, long c);

/// Difference count up to which WilcoxonSignedRankP counts the exact distribution.
inline constexpr long kWilcoxonExactMaxPairs = 25;

/// Two-sided p of Wilcoxon's signed-rank test (Wilcoxon 1945) on paired differences, e.g. one
/// policy's task time minus the baseline's over the episodes both completed. Zero differences
/// are dropped (Wilcoxon's convention) and tied |d| share their mean rank; the statistic is W+,
/// the rank sum of the positive differences. Exact for at most kWilcoxonExactMaxPairs nonzero
/// differences without ties (W+'s distribution counted over the 2^n equally likely sign
/// patterns), else the normal approximation: mean n(n+1)/4, variance n(n+1)(2n+1)/24 less
/// sum(t^3 - t)/48 over the groups of t tied |d|, continuity correction 0.5. No nonzero
/// difference gives 1.
double WilcoxonSignedRankP(const std::vector<double>& differences);

}  // namespace kitchensim::cli
