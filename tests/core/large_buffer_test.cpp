#include "core/large_buffer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <numeric>

namespace navbed {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

bool AllZero(const unsigned char* p, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    if (p[k] != 0) return false;
  }
  return true;
}

TEST(LargeBuffer, IsWritableAlignedAndZeroWhenAskedEvenWhenReused) {
  const std::size_t bytes = 3 * kHugePage + 12345;  // not a whole number of pages
  auto* first = static_cast<unsigned char*>(AllocateLarge(bytes, true));
  ASSERT_NE(first, nullptr);
  if (LargeBuffersMapped()) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(first) % kHugePage, 0u);
  }
  EXPECT_TRUE(AllZero(first, bytes));
  std::memset(first, 0xab, bytes);  // every byte writable
  ReleaseLarge(first, bytes);
  // Released regions are kept: the next of the same size is the same memory, cleared on request.
  auto* again = static_cast<unsigned char*>(AllocateLarge(bytes, true));
  if (LargeBuffersMapped()) {
    EXPECT_EQ(again, first);
  }
  EXPECT_TRUE(AllZero(again, bytes));
  ReleaseLarge(again, bytes);
}

TEST(LargeBuffer, RegionsOfOtherSizesAreNotHandedOutTwice) {
  const std::size_t a = kLargeBytes, b = 5 * kHugePage;
  void* p = AllocateLarge(a, false);
  void* q = AllocateLarge(b, false);
  void* r = AllocateLarge(a, false);
  EXPECT_NE(p, q);
  EXPECT_NE(p, r);
  EXPECT_NE(q, r);
  ReleaseLarge(p, a);
  ReleaseLarge(q, b);
  ReleaseLarge(r, a);
}

TEST(LargeBuffer, VectorsOfEverySizeHoldTheirValues) {
  // Below the threshold (operator new), at it, and well above it, growing through both.
  for (const std::size_t n : {std::size_t{1}, kLargeBytes / sizeof(double) - 1,
                              kLargeBytes / sizeof(double), 3 * kHugePage / sizeof(double)}) {
    LargeVector<double> v(n);
    std::iota(v.begin(), v.end(), 0.0);
    LargeVector<double> copy = v;
    copy.push_back(-1.0);
    ASSERT_EQ(copy.size(), n + 1);
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(copy[k], static_cast<double>(k)) << n << " " << k;
    EXPECT_EQ(copy.back(), -1.0);
  }
}

}  // namespace
}  // namespace navbed
