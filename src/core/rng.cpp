#include "core/rng.hpp"

#include <cmath>

#include "core/check.hpp"
#include "core/hash.hpp"

namespace navbed {
namespace {

__extension__ typedef unsigned __int128 Uint128;  // GCC and Clang; -Wpedantic-clean

constexpr std::uint64_t RotateLeft(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t HashStreamName(std::string_view name) {
  return Fnv1a(kFnv1aOffset, name.data(), name.size());
}

Rng::Rng(std::uint64_t seed) {
  std::uint64_t mix = seed;
  for (std::uint64_t& word : state_) word = SplitMix64(mix);
}

Rng Rng::ForStream(std::uint64_t episode_seed, std::string_view name) {
  // Mix the name's hash through one SplitMix64 step so that nearby seeds and similar names
  // do not give correlated initial states.
  std::uint64_t mix = episode_seed ^ HashStreamName(name);
  return Rng(SplitMix64(mix));
}

std::uint64_t Rng::NextU64() {
  const std::uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = RotateLeft(state_[3], 45);
  return result;
}

double Rng::Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

double Rng::Uniform(double lo, double hi) {
  NAVBED_CHECK(lo <= hi, lo, hi);
  return lo + (hi - lo) * Uniform01();
}

std::int64_t Rng::UniformInt(std::int64_t lo, std::int64_t hi) {
  NAVBED_CHECK(lo <= hi, lo, hi);
  const std::uint64_t range = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  if (range == UINT64_MAX) return static_cast<std::int64_t>(NextU64());
  const std::uint64_t span = range + 1;
  // Lemire (2019): multiply into 128 bits and reject the few low products that would bias.
  Uint128 product = static_cast<Uint128>(NextU64()) * span;
  std::uint64_t low = static_cast<std::uint64_t>(product);
  if (low < span) {
    const std::uint64_t threshold = (0 - span) % span;
    while (low < threshold) {
      product = static_cast<Uint128>(NextU64()) * span;
      low = static_cast<std::uint64_t>(product);
    }
  }
  return lo + static_cast<std::int64_t>(static_cast<std::uint64_t>(product >> 64));
}

double Rng::Normal(double mean, double stddev) {
  double u = 0.0, v = 0.0, s = 0.0;
  do {
    u = 2.0 * Uniform01() - 1.0;
    v = 2.0 * Uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  // The second variate (v * factor) is dropped on purpose: caching it would make a stream's
  // sequence depend on how its draws interleave with other distributions.
  return mean + stddev * u * std::sqrt(-2.0 * std::log(s) / s);
}

bool Rng::Bernoulli(double p) { return Uniform01() < p; }

}  // namespace navbed
