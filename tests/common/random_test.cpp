#include "common/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kitchensim {
namespace {

TEST(RandomStreamTest, SameSeedSameNumbersDerivedStreamsDiffer) {
  RandomStream a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Uniform(0, 1), b.Uniform(0, 1));
  EXPECT_NE(DeriveSeed(42, "noise"), DeriveSeed(42, "drops"));
  EXPECT_EQ(DeriveSeed(42, "noise"), DeriveSeed(42, "noise"));
  EXPECT_NE(DeriveSeed(42, std::uint64_t{0}), DeriveSeed(42, std::uint64_t{1}));
}

TEST(RandomStreamTest, MomentsMatchTheDistributions) {
  RandomStream r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0, usum = 0;
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(1.0, 2.0);
    sum += x;
    sum2 += x * x;
    usum += r.Uniform(-1.0, 3.0);
    hits += r.Bernoulli(0.25);
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  // 5 standard errors: sigma/sqrt(n) = 2/447 for the mean
  EXPECT_NEAR(mean, 1.0, 5 * 2.0 / std::sqrt(n));
  EXPECT_NEAR(var, 4.0, 5 * 4.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(usum / n, 1.0, 5 * (4.0 / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_NEAR(hits / double(n), 0.25, 5 * std::sqrt(0.25 * 0.75 / n));
}

TEST(RandomStreamTest, IntegerCoversTheClosedRange) {
  RandomStream r(3);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    const auto v = r.Integer(-1, 1);
    ASSERT_GE(v, -1);
    ASSERT_LE(v, 1);
    ++counts[v + 1];
  }
  for (int c : counts) EXPECT_GT(c, 800);
}

}  // namespace
}  // namespace kitchensim
