#include "core/large_buffer.hpp"

// Under AddressSanitizer the buffers are operator new's, whose bounds it checks.
#if defined(__SANITIZE_ADDRESS__)
#define NAVBED_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NAVBED_ASAN 1
#endif
#endif
#if __has_include(<sys/mman.h>) && !defined(NAVBED_ASAN)
#include <sys/mman.h>
#define NAVBED_HAS_MMAP 1
#endif

#include <cstdint>
#include <cstring>
#include <mutex>

namespace navbed {
namespace {

#ifdef NAVBED_HAS_MMAP

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t RegionBytes(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

/// Released regions, newest last, and their bytes in all.
struct Spares {
  struct Region {
    void* p;
    std::size_t bytes;
  };
  std::mutex mutex;
  std::vector<Region> regions;
  std::size_t total = 0;
};

Spares& TheSpares() {
  static Spares* spares = new Spares;  // never destroyed: buffers may be freed at exit
  return *spares;
}

/// A spare region of exactly `bytes`, or null.
void* TakeSpare(std::size_t bytes) {
  Spares& s = TheSpares();
  std::lock_guard<std::mutex> lock(s.mutex);
  for (std::size_t k = s.regions.size(); k-- > 0;) {
    if (s.regions[k].bytes != bytes) continue;
    void* p = s.regions[k].p;
    s.regions.erase(s.regions.begin() + static_cast<std::ptrdiff_t>(k));
    s.total -= bytes;
    return p;
  }
  return nullptr;
}

/// A fresh mapping of `bytes` (a multiple of the huge page) aligned to a huge page.
void* MapRegion(std::size_t bytes) {
  void* raw =
      mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto begin = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (begin + kHugePage - 1) & ~(kHugePage - 1);
  if (aligned > begin) munmap(raw, aligned - begin);
  const std::uintptr_t tail = begin + bytes + kHugePage - (aligned + bytes);
  if (tail > 0) munmap(reinterpret_cast<void*>(aligned + bytes), tail);
  void* p = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
  madvise(p, bytes, MADV_HUGEPAGE);  // a hint: without it, ordinary pages
#endif
  return p;
}

#endif

}  // namespace

bool LargeBuffersMapped() {
#ifdef NAVBED_HAS_MMAP
  return true;
#else
  return false;
#endif
}

void* AllocateLarge(std::size_t bytes, bool zeroed) {
#ifdef NAVBED_HAS_MMAP
  const std::size_t region = RegionBytes(bytes);
  if (void* p = TakeSpare(region)) {
    if (zeroed) std::memset(p, 0, bytes);
    return p;
  }
  return MapRegion(region);  // zero already
#else
  void* p = ::operator new(bytes);
  if (zeroed) std::memset(p, 0, bytes);
  return p;
#endif
}

void ReleaseLarge(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
#ifdef NAVBED_HAS_MMAP
  const std::size_t region = RegionBytes(bytes);
  Spares& s = TheSpares();
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.total + region <= kLargeCacheBytes) {
      try {
        s.regions.push_back(Spares::Region{p, region});
        s.total += region;
        return;
      } catch (const std::bad_alloc&) {  // then it is unmapped
      }
    }
  }
  munmap(p, region);
#else
  ::operator delete(p);
#endif
}

}  // namespace navbed
