#pragma once
// Which condition fills the ghosts behind each boundary face of a block, as a table per side built once
// from the block's regions (the last region covering a face wins, as apply_boundaries applies them in
// order), so that the implicit operator's boundary terms look a face's rule up instead of scanning the
// region list per cell. Faces of block-to-block interfaces have no rule: their ghosts are the
// neighbour's cells.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "flow/boundary.hpp"

namespace freeflight::flow {

class GhostRules {
 public:
  // Rebuilds the table when the regions or the cell counts differ from those it was built for (cheap
  // otherwise: one comparison of the region list).
  void update(const std::vector<BoundaryRegion>& regions, const std::array<int, 3>& cells);

  // The condition behind the face on `side` of boundary cell `cell` (which must lie on that side).
  std::optional<BcKind> at(Side side, const std::array<int, 3>& cell) const {
    const int s = static_cast<int>(side);
    const int d = side_dir(side);
    const int a = (d + 1) % 3, b = (d + 2) % 3;
    const std::uint8_t r = m_rule[s][std::size_t(cell[a]) + std::size_t(m_cells[a]) * std::size_t(cell[b])];
    if (r == no_rule) return std::nullopt;
    return static_cast<BcKind>(r);
  }

 private:
  static constexpr std::uint8_t no_rule = 0xff;
  std::array<std::vector<std::uint8_t>, 6> m_rule;
  std::array<int, 3> m_cells{-1, -1, -1};
  std::vector<BoundaryRegion> m_built_from;
};

}  // namespace freeflight::flow
