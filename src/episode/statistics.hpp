#pragma once
/// The statistics `navbed report` gives, each checked against known values in the tests.

#include <cstdint>
#include <vector>

namespace navbed::episode {

struct Interval {
  double estimate = 0.0, lo = 0.0, hi = 0.0;
};

/// The q-quantile of `values` (q in [0, 1]), navbed's one definition: the sorted values' entry
/// at floor(q (n - 1)), so q = 0 is the minimum, q = 1 the maximum, and the value is always one
/// of the samples. Empty input: 0. Used for p5_clearance_m, control_ms_p99, the report's p5
/// and the benchmarks alike.
double Percentile(std::vector<double> values, double q);

/// The Wilson score interval for k successes in n trials at z = 1.96 (95 %); n = 0 gives
/// [0, 1]. Unlike the normal approximation it stays inside [0, 1] and is not degenerate at
/// 0/n or n/n.
Interval Wilson(int successes, int trials, double z = 1.96);

/// The percentile bootstrap interval (2.5 %, 97.5 %) of the mean of `values`: `resamples`
/// resamples drawn from Rng(seed), so the same input gives the same interval. Empty input:
/// all NaN.
Interval BootstrapMean(const std::vector<double>& values, int resamples = 2000, std::uint64_t seed = 1);

/// McNemar's exact test on the discordant pairs of a paired comparison: b pairs where only
/// the first succeeded, c where only the second did. The two-sided p-value of the binomial
/// test of b against Binomial(b + c, 1/2).
double McNemarExactP(int b, int c);

}  // namespace navbed::episode
