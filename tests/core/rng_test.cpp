#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace navbed {
namespace {

// SplitMix64's first output from state 0 is the published reference value.
TEST(SplitMix64, MatchesReferenceOutput) {
  std::uint64_t state = 0;
  EXPECT_EQ(SplitMix64(state), 0xe220a8397b1dcdafULL);
}

// xoshiro256** seeded through SplitMix64 matches an independent Python transcription of
// Vigna's reference code (the values were printed by it, not by navbed).
TEST(Rng, MatchesIndependentReferenceSequence) {
  Rng rng(42);
  EXPECT_EQ(rng.NextU64(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(rng.NextU64(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(rng.NextU64(), 0xae17533239e499a1ULL);
}

// The same (seed, name) gives the same stream; different names or seeds give different ones.
TEST(Rng, StreamsAreReproducibleAndDistinct) {
  Rng a = Rng::ForStream(7, "lidar"), b = Rng::ForStream(7, "lidar");
  Rng c = Rng::ForStream(7, "obstacle/0"), d = Rng::ForStream(8, "lidar");
  for (int k = 0; k < 100; ++k) ASSERT_EQ(a.NextU64(), b.NextU64());
  std::set<std::uint64_t> firsts{Rng::ForStream(7, "lidar").NextU64(), c.NextU64(), d.NextU64()};
  EXPECT_EQ(firsts.size(), 3u);
}

// Drawing from one stream does not change another: the property that lets lidar noise be
// added without changing how obstacles move.
TEST(Rng, DrawsFromOneStreamDoNotAffectAnother) {
  Rng obstacles_alone = Rng::ForStream(3, "obstacle/0");
  std::vector<double> reference;
  for (int k = 0; k < 50; ++k) reference.push_back(obstacles_alone.Uniform01());
  Rng lidar = Rng::ForStream(3, "lidar");
  Rng obstacles = Rng::ForStream(3, "obstacle/0");
  for (int k = 0; k < 50; ++k) {
    for (int n = 0; n < 7; ++n) lidar.Normal(0.0, 1.0);
    ASSERT_EQ(obstacles.Uniform01(), reference[k]);
  }
}

// Uniform01 lies in [0, 1) with mean 1/2 and variance 1/12 (within 5 standard errors).
TEST(Rng, UniformHasTheRightMoments) {
  Rng rng(1);
  const int n = 200000;
  double sum = 0, sum_sq = 0;
  for (int k = 0; k < n; ++k) {
    const double u = rng.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / n, variance = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(variance, 1.0 / 12.0, 0.002);
}

// Normal(mean, sd) has that mean and standard deviation (within 5 standard errors).
TEST(Rng, NormalHasTheRightMoments) {
  Rng rng(2);
  const int n = 200000;
  double sum = 0, sum_sq = 0;
  for (int k = 0; k < n; ++k) {
    const double x = rng.Normal(3.0, 0.5);
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 3.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.5, 5 * 0.5 / std::sqrt(2.0 * n));
}

// UniformInt covers [lo, hi] inclusively with equal frequencies (chi-square, 9 dof, p ~ 1e-6).
TEST(Rng, UniformIntIsUnbiasedAndInclusive) {
  Rng rng(5);
  std::vector<int> counts(10, 0);
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const std::int64_t v = rng.UniformInt(-3, 6);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 6);
    ++counts[static_cast<std::size_t>(v + 3)];
  }
  double chi2 = 0;
  for (int c : counts) chi2 += (c - n / 10.0) * (c - n / 10.0) / (n / 10.0);
  EXPECT_LT(chi2, 40.0);
  EXPECT_EQ(rng.UniformInt(4, 4), 4);
}

}  // namespace
}  // namespace navbed
