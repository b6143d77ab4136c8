#pragma once
/// 64-bit FNV-1a, for stable hashes of names and of states' bits (determinism checks):
/// the same bytes give the same hash on every platform and release.

#include <cstddef>
#include <cstdint>

namespace navbed {

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;

/// Folds `size` bytes at `data` into `hash` (start from kFnv1aOffset).
inline std::uint64_t Fnv1a(std::uint64_t hash, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    hash ^= bytes[k];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace navbed
