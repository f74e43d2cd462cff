#include "cli/sweep/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace kitchensim::cli
