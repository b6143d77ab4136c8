#pragma once
/// Memory for the large buffers a map's set-up makes (grids, distance fields, a search's
/// per-cell state): 256 KiB and up, mapped in whole 2 MiB pages marked for transparent huge
/// pages.
///
/// Why: on the virtual machines navbed is measured on, the first write to a 4 KiB page of
/// fresh memory costs about 4.5 us (the host backs the guest's page on demand), 1.1 ns a byte:
/// the 0.02 m cave's fields and searches spent most of its 25 ms set-up there. A huge page is
/// one fault for 2 MiB (about 0.1 ms): the same buffer an order of magnitude sooner. Where the
/// kernel has no huge pages for it (THP "never", or none free), the memory is ordinary pages;
/// without mmap, or under AddressSanitizer, it is operator new's. The values are the same
/// either way.
///
/// Released regions are kept for reuse (up to kLargeCacheBytes in all), so that a batch's
/// episodes of one map size reuse the same memory without faults or system calls, as the
/// heap's reuse did before. Thread-safe.

#include <cstddef>
#include <limits>
#include <memory>
#include <new>
#include <vector>

namespace navbed {

/// Buffers of this many bytes and more are large; smaller ones are operator new's. A huge
/// page's fault (about 0.1 ms) costs what 90 KiB of small pages' do: from a few hundred KiB
/// on, the huge page is the sooner even when most of it stays unused.
constexpr std::size_t kLargeBytes = std::size_t{128} << 10;
/// Released large regions kept for reuse, bytes at most.
constexpr std::size_t kLargeCacheBytes = std::size_t{128} << 20;

/// Whether large buffers are mapped as above here: not without mmap, nor under
/// AddressSanitizer (whose bounds checks need operator new's memory).
bool LargeBuffersMapped();
/// `bytes` (>= kLargeBytes) of memory aligned to 2 MiB where it is mapped; all zero when
/// `zeroed` (a fresh mapping is; a reused region is cleared). Throws std::bad_alloc.
void* AllocateLarge(std::size_t bytes, bool zeroed);
/// Gives back what AllocateLarge(bytes, ...) returned.
void ReleaseLarge(void* p, std::size_t bytes) noexcept;

/// A std::allocator that takes large blocks from AllocateLarge.
template <typename T>
struct LargeAllocator {
  using value_type = T;
  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_alloc();
    if (n * sizeof(T) < kLargeBytes) return std::allocator<T>().allocate(n);
    return static_cast<T*>(AllocateLarge(n * sizeof(T), false));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kLargeBytes) return std::allocator<T>().deallocate(p, n);
    ReleaseLarge(p, n * sizeof(T));
  }
  template <typename U>
  bool operator==(const LargeAllocator<U>&) const noexcept {
    return true;
  }
  template <typename U>
  bool operator!=(const LargeAllocator<U>&) const noexcept {
    return false;
  }
};

/// A vector whose large storage comes from AllocateLarge.
template <typename T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

}  // namespace navbed
