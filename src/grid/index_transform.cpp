#include "grid/index_transform.hpp"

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

}  // namespace freeflight::grid
