// The large arrays' allocator (core/large_pages.hpp): small arrays from operator new, large ones mapped
// on their own, aligned to a huge page; both behave as std::vector's storage.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "core/ghosted_array.hpp"
#include "core/large_pages.hpp"

namespace freeflight {
namespace {

TEST(LargePages, ALargeArrayStartsOnAHugePage) {
  LargeVector<double> v(huge_page_bytes / sizeof(double) + 7, 1.5);
  if (map_large_arrays) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % huge_page_bytes, 0u);
  }
  EXPECT_EQ(v.front(), 1.5);
  EXPECT_EQ(v.back(), 1.5);
}

TEST(LargePages, ArraysBehaveAsVectorsAcrossTheThreshold) {
  // Grown one element at a time from small to large: every reallocation crosses from operator new to a
  // mapping and copies what it held.
  LargeVector<double> v;
  const std::size_t n = 3 * huge_page_bytes / sizeof(double);
  for (std::size_t i = 0; i < n; ++i) v.push_back(double(i));
  EXPECT_EQ(std::accumulate(v.begin(), v.end(), 0.0), 0.5 * double(n) * double(n - 1));
  LargeVector<double> copy = v;
  v.clear();
  v.shrink_to_fit();
  EXPECT_EQ(copy[n - 1], double(n - 1));
  copy.assign(5, 2.0);  // back below the threshold's use, the mapping kept until the vector goes
  EXPECT_EQ(copy.size(), 5u);
}

TEST(LargePages, AGhostedArrayKeepsItsFill) {
  GhostedArray<double> a({40, 40, 40}, 2, 5, 0.25);
  ASSERT_GE(a.storage().size() * sizeof(double), huge_page_bytes);
  for (double x : a.storage()) ASSERT_EQ(x, 0.25);
  const GhostedArray<double> b = a;
  EXPECT_EQ(b.storage(), a.storage());
}

}  // namespace
}  // namespace freeflight
