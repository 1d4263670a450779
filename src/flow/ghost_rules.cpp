#include "flow/ghost_rules.hpp"

namespace freeflight::flow {

void GhostRules::update(const std::vector<BoundaryRegion>& regions, const std::array<int, 3>& cells) {
  if (cells == m_cells && regions == m_built_from) return;
  m_cells = cells;
  m_built_from = regions;
  for (int s = 0; s < 6; ++s) {
    const int d = side_dir(static_cast<Side>(s));
    const int a = (d + 1) % 3, b = (d + 2) % 3;
    m_rule[s].assign(std::size_t(cells[a]) * std::size_t(cells[b]), no_rule);
  }
  for (const BoundaryRegion& r : regions) {
    const int s = static_cast<int>(r.side);
    const int d = side_dir(r.side);
    const int a = (d + 1) % 3, b = (d + 2) % 3;
    for (int ib = std::max(r.cells.lo[b], 0); ib < std::min(r.cells.hi[b], cells[b]); ++ib)
      for (int ia = std::max(r.cells.lo[a], 0); ia < std::min(r.cells.hi[a], cells[a]); ++ia)
        m_rule[s][std::size_t(ia) + std::size_t(cells[a]) * std::size_t(ib)] =
            static_cast<std::uint8_t>(r.kind);
  }
}

}  // namespace freeflight::flow
