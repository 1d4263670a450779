#include "grid/structured_block.hpp"

#include <fmt/core.h>

#include <cassert>

#include "core/error.hpp"

namespace freeflight::grid {

StructuredBlock::StructuredBlock(std::string name, int index, std::array<int, 3> cells, std::string source)
    : m_name(std::move(name)), m_index(index), m_source(std::move(source)), m_cells(cells) {
  for (int d = 0; d < 3; ++d)
    if (cells[d] < 1)
      throw InputError(
          fmt::format("block '{}': {} cells in direction {} (need at least 1)", m_name, cells[d], "ijk"[d]));
  m_vertices = GhostedArray<double>(vertex_counts(), block_ghosts, 3, 0.0);
  m_iblank = GhostedArray<int>(cells, block_ghosts, 1, iblank_active);
}

void extrapolate_ghost_vertices(StructuredBlock& block) {
  auto x = block.vertices().view();
  const auto n = block.vertex_counts();
  const int g = block_ghosts;
  // Direction d is extrapolated over the full (ghosted) range of the directions already done and the
  // interior range of the others, so after d = 2 every ghost vertex has a value.
  for (int d = 0; d < 3; ++d) {
    IndexBox box{{0, 0, 0}, n};
    for (int e = 0; e < d; ++e) {
      box.lo[e] = -g;
      box.hi[e] = n[e] + g;
    }
    box.lo[d] = 0;
    box.hi[d] = 1;  // iterate over the face d = 0; the index d is set below
    for_each_index(box, [&](int i, int j, int k) {
      std::array<int, 3> idx{i, j, k};
      auto at = [&](int m, int c) -> double& {
        idx[d] = m;
        return x(idx[0], idx[1], idx[2], c);
      };
      for (int c = 0; c < 3; ++c) {
        for (int m = -1; m >= -g; --m) at(m, c) = 2.0 * at(m + 1, c) - at(m + 2, c);
        for (int m = n[d]; m < n[d] + g; ++m) at(m, c) = 2.0 * at(m - 1, c) - at(m - 2, c);
      }
    });
  }
}

std::string describe(const StructuredBlock& block) {
  const std::string src = block.source().empty() ? std::string("(unnamed)") : block.source();
  return fmt::format("grid {} block {} '{}'", src, block.index() + 1, block.name());
}

}  // namespace freeflight::grid
