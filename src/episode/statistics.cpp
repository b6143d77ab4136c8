#include "episode/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rng.hpp"

namespace navbed::episode {

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  return values[static_cast<std::size_t>(rank)];
}

Interval Wilson(int k, int n, double z) {
  if (n <= 0) return Interval{std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return Interval{p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval BootstrapMean(const std::vector<double>& values, int resamples, std::uint64_t seed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty()) return Interval{nan, nan, nan};
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(values.size());
  Rng rng(seed);
  std::vector<double> means;
  means.reserve(static_cast<std::size_t>(resamples));
  const auto n = static_cast<std::int64_t>(values.size());
  for (int r = 0; r < resamples; ++r) {
    double s = 0.0;
    for (std::int64_t k = 0; k < n; ++k) s += values[static_cast<std::size_t>(rng.UniformInt(0, n - 1))];
    means.push_back(s / static_cast<double>(n));
  }
  std::sort(means.begin(), means.end());
  const auto at = [&](double q) {
    const std::size_t i = std::min(means.size() - 1, static_cast<std::size_t>(std::floor(q * (means.size() - 1) + 0.5)));
    return means[i];
  };
  return Interval{mean, at(0.025), at(0.975)};
}

double McNemarExactP(int b, int c) {
  const int n = b + c;
  if (n == 0) return 1.0;
  const int k = std::min(b, c);
  // P(X <= k) for X ~ Binomial(n, 1/2), in logs for large n.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  }
  return std::min(1.0, 2.0 * tail);
}

}  // namespace navbed::episode
