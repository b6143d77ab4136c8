#pragma once
/// Seeded random numbers with one independent stream per component.
///
/// Every random draw in an episode comes from an Rng made by Rng::ForStream(episode_seed,
/// "name"), so each component ("lidar", "obstacle/3", "unknown_obstacles", ...) owns its own
/// sequence: adding noise to the lidar does not change how the obstacles move. The generator
/// is xoshiro256** (Blackman and Vigna 2018) seeded through SplitMix64, and the distributions
/// are written out here rather than taken from <random>, whose distributions differ between
/// standard libraries: the same seed gives the same numbers, bit for bit, on every platform.
/// Not thread-safe; give each thread its own stream.

#include <array>
#include <cstdint>
#include <string_view>

namespace navbed {

/// SplitMix64 step: advances `state` and returns the next output (Vigna's reference).
std::uint64_t SplitMix64(std::uint64_t& state);

/// 64-bit FNV-1a hash of a stream name; stable across platforms and releases.
std::uint64_t HashStreamName(std::string_view name);

class Rng {
 public:
  /// A generator whose whole state derives from `seed` through SplitMix64.
  explicit Rng(std::uint64_t seed);

  /// The stream `name` of the episode with seed `episode_seed`. Streams with different names
  /// are statistically independent; the same (seed, name) always gives the same sequence.
  static Rng ForStream(std::uint64_t episode_seed, std::string_view name);

  /// Next raw 64-bit output of xoshiro256**.
  std::uint64_t NextU64();
  /// Uniform in [0, 1), with 53 random bits.
  double Uniform01();
  /// Uniform in [lo, hi). Requires lo <= hi.
  double Uniform(double lo, double hi);
  /// Uniform integer in [lo, hi], unbiased (Lemire's multiply-and-reject). Requires lo <= hi.
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi);
  /// Normal with the given mean and standard deviation (Marsaglia's polar method).
  double Normal(double mean, double stddev);
  /// True with probability p (p outside [0, 1] is clamped).
  bool Bernoulli(double p);

 private:
  std::array<std::uint64_t, 4> state_{};
};

}  // namespace navbed
