#include "grid/index_transform.hpp"

#include <fmt/core.h>

#include <cstdlib>

#include "core/error.hpp"

namespace freeflight::grid {

std::vector<IndexTransform> proper_orientations() {
  static constexpr std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::vector<IndexTransform> out;
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s) {
      IndexTransform t;
      t.axis = p;
      t.sign = {(s & 1) ? -1 : 1, (s & 2) ? -1 : 1, (s & 4) ? -1 : 1};
      if (t.proper()) out.push_back(t);
    }
  return out;
}

IndexTransform from_cgns(std::array<int, 3> transform, std::array<int, 3> begin_a,
                         std::array<int, 3> begin_b) {
  IndexTransform t;
  bool used[3] = {false, false, false};
  for (int d = 0; d < 3; ++d) {
    const int e = std::abs(transform[d]) - 1;
    if (e < 0 || e > 2 || used[e])
      throw InputError(fmt::format("CGNS Transform [{}, {}, {}] is not a signed permutation of [1, 2, 3]",
                                   transform[0], transform[1], transform[2]));
    used[e] = true;
    t.axis[d] = e;
    t.sign[d] = transform[d] > 0 ? 1 : -1;
  }
  // begin_b = offset + sign * begin_a, direction by direction.
  for (int d = 0; d < 3; ++d) t.offset[t.axis[d]] = begin_b[t.axis[d]] - t.sign[d] * begin_a[d];
  return t;
}

}  // namespace freeflight::grid
