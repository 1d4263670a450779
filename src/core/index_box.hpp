#pragma once
// A box of structured (i, j, k) indices, lower bound inclusive, upper bound exclusive.

#include <array>
#include <cstdint>

namespace freeflight {

struct IndexBox {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{0, 0, 0};

  constexpr int size(int d) const { return hi[d] - lo[d]; }
  constexpr std::int64_t count() const {
    return (size(0) <= 0 || size(1) <= 0 || size(2) <= 0) ? 0 : std::int64_t(size(0)) * size(1) * size(2);
  }
  constexpr bool contains(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
  constexpr IndexBox grown(int n) const {
    return {{lo[0] - n, lo[1] - n, lo[2] - n}, {hi[0] + n, hi[1] + n, hi[2] + n}};
  }
  friend constexpr bool operator==(const IndexBox&, const IndexBox&) = default;
};

// Calls f(i, j, k) over the box with i innermost (contiguous in memory for our arrays).
template <class F>
constexpr void for_each_index(const IndexBox& box, F&& f) {
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = box.lo[0]; i < box.hi[0]; ++i) f(i, j, k);
}

}  // namespace freeflight
