#include "cli/sweep/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace kitchensim::cli {
namespace {

TEST(WilsonIntervalTest, MatchesTextbookValues) {
  // 8/10: the Wilson 95% score interval is [0.4902, 0.9433] (R: prop.test(8, 10, correct = FALSE))
  const Interval a = WilsonInterval(8, 10);
  EXPECT_NEAR(a.lo, 0.4902, 5e-5);
  EXPECT_NEAR(a.hi, 0.9433, 5e-5);
  // 0/10: lower bound 0 exactly, upper z^2 / (n + z^2) = 3.8415 / 13.8415 = 0.2775
  const Interval b = WilsonInterval(0, 10);
  EXPECT_EQ(b.lo, 0.0);
  EXPECT_NEAR(b.hi, 0.2775, 5e-5);
  // symmetric: k/n and (n-k)/n mirror about 1/2
  const Interval c = WilsonInterval(2, 10);
  EXPECT_NEAR(c.lo, 1 - a.hi, 1e-12);
  EXPECT_NEAR(c.hi, 1 - a.lo, 1e-12);
  // the bound at p = 0 (p = 1) is exactly 0 (1) for every n: 0/7 once gave 2.78e-17, which
  // aggregate.csv printed as if it were a number
  for (long n = 1; n <= 200; ++n) {
    EXPECT_EQ(WilsonInterval(0, n).lo, 0.0) << n;
    EXPECT_EQ(WilsonInterval(n, n).hi, 1.0) << n;
  }
  const Interval none = WilsonInterval(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

TEST(McNemarTest, ExactForFewDiscordantPairs) {
  // b = 1, c = 8: 2 * P(X <= 1 | Bin(9, 1/2)) = 2 * (1 + 9) / 512 = 0.0390625
  EXPECT_DOUBLE_EQ(McNemarP(1, 8), 20.0 / 512.0);
  EXPECT_DOUBLE_EQ(McNemarP(8, 1), 20.0 / 512.0);
  // b = 0, c = 5: 2 / 32
  EXPECT_DOUBLE_EQ(McNemarP(0, 5), 2.0 / 32.0);
  // balanced counts give no evidence; the doubled tail is capped at 1
  EXPECT_EQ(McNemarP(3, 3), 1.0);
  EXPECT_EQ(McNemarP(0, 0), 1.0);
}

TEST(McNemarTest, ChiSquareWithContinuityCorrectionForManyPairs) {
  // b = 10, c = 30: (|10 - 30| - 1)^2 / 40 = 9.025, chi-square(1) tail = erfc(sqrt(9.025 / 2))
  // = 0.002663 (printed tables: 0.00266)
  EXPECT_NEAR(McNemarP(10, 30), 0.002663, 5e-6);
}

TEST(MedianTest, OddAndEvenCounts) {
  EXPECT_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(Median({4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_EQ(Median({7.0}), 7.0);
}

TEST(BootstrapTest, DeterministicAndAroundTheMedian) {
  std::vector<double> values;
  for (int i = 1; i <= 51; ++i) values.push_back(i);
  RandomStream a(5), b(5);
  const Interval x = BootstrapMedianInterval(values, a);
  const Interval y = BootstrapMedianInterval(values, b);
  EXPECT_EQ(x.lo, y.lo);
  EXPECT_EQ(x.hi, y.hi);
  // the sample median of 1..51 is 26; its standard error is about 1.2533 * sigma / sqrt(n)
  // = 1.2533 * 14.7 / 7.14 = 2.6, so the 95% interval spans roughly 26 -+ 5
  EXPECT_LT(x.lo, 26.0);
  EXPECT_GT(x.hi, 26.0);
  EXPECT_GT(x.lo, 26.0 - 10);
  EXPECT_LT(x.hi, 26.0 + 10);
  RandomStream c(5);
  const Interval constant = BootstrapMedianInterval({2.5, 2.5, 2.5}, c);
  EXPECT_EQ(constant.lo, 2.5);
  EXPECT_EQ(constant.hi, 2.5);
}

// Hollander and Wolfe (1973, p. 29), the depression scores before and after treatment that R's
// wilcox.test documents: V = 40 for n = 9, one-sided p = 10/512 = 0.01953 (R prints 0.01953).
TEST(WilcoxonTest, ExactOnTheHollanderWolfeDepressionData) {
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  std::vector<double> d, reversed;
  for (std::size_t i = 0; i < x.size(); ++i) {
    d.push_back(x[i] - y[i]);
    reversed.push_back(y[i] - x[i]);
  }
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankP(d), 20.0 / 512.0);
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankP(reversed), 20.0 / 512.0);
}

// The exact branch against a count over every one of the 2^n sign patterns.
TEST(WilcoxonTest, ExactMatchesEnumeratingEverySignPattern) {
  for (int n = 1; n <= 14; ++n) {
    std::vector<double> d;
    for (int i = 0; i < n; ++i) d.push_back((i % 3 == 0 ? -1.0 : 1.0) * (0.1 + 0.37 * i));
    double w_plus = 0.0;  // |d| grows with i: the rank of d[i] is i + 1
    for (int i = 0; i < n; ++i) w_plus += d[i] > 0 ? i + 1 : 0;
    const double mean = n * (n + 1) / 4.0;
    long extreme = 0;
    for (std::uint32_t signs = 0; signs < (1u << n); ++signs) {
      double w = 0.0;
      for (int i = 0; i < n; ++i) w += (signs >> i) & 1u ? i + 1 : 0;
      extreme += std::abs(w - mean) >= std::abs(w_plus - mean) ? 1 : 0;
    }
    EXPECT_NEAR(WilcoxonSignedRankP(d), std::ldexp(static_cast<double>(extreme), -n), 1e-12)
        << "n = " << n;
  }
}

TEST(WilcoxonTest, ZerosDroppedTiesByTheNormalApproximation) {
  EXPECT_EQ(WilcoxonSignedRankP({}), 1.0);
  EXPECT_EQ(WilcoxonSignedRankP({0.0, 0.0}), 1.0);
  EXPECT_EQ(WilcoxonSignedRankP({0.0, 2.0, -1.0, 0.0}), WilcoxonSignedRankP({2.0, -1.0}));
  // ten equal differences: W+ = 55, mean 27.5, variance 10*11*21/24 - (1000 - 10)/48 = 75.625,
  // z = (55 - 27.5 - 0.5) / sqrt(75.625) = 3.1048, p = erfc(z / sqrt 2) = 0.001904
  EXPECT_NEAR(WilcoxonSignedRankP(std::vector<double>(10, 1.0)), 0.001904, 5e-6);
  // a sample symmetric about 0 is no evidence at all
  EXPECT_NEAR(WilcoxonSignedRankP({-3.0, -2.0, -1.0, 1.0, 2.0, 3.0}), 1.0, 1e-12);
}

}  // namespace
}  // namespace kitchensim::cli
