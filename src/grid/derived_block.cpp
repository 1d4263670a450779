#include "grid/derived_block.hpp"

#include <fmt/core.h>

#include <stdexcept>

namespace freeflight::grid {

IndexTransform anchored(const IndexTransform& t, const std::array<int, 3>& cells) {
  IndexTransform a = t;
  // Vertex 0 goes to 0 along a direction kept, to cells[d] along a reversed one.
  for (int d = 0; d < 3; ++d) a.offset[t.axis[d]] = t.sign[d] < 0 ? cells[d] : 0;
  return a;
}

StructuredBlock reoriented(const StructuredBlock& b, const IndexTransform& t) {
  if (!t.proper())
    throw std::invalid_argument(fmt::format("reoriented: transform [{}, {}, {}] is not a proper orientation",
                                            t.cgns_code(0), t.cgns_code(1), t.cgns_code(2)));
  const IndexTransform m = anchored(t, b.cells());
  std::array<int, 3> n{};
  for (int d = 0; d < 3; ++d) n[t.axis[d]] = b.cells()[d];
  StructuredBlock r(b.name(), b.index(), n, b.source());
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    const auto v = m.vertex({i, j, k});
    r.set_vertex(v[0], v[1], v[2], b.vertex(i, j, k));
  });
  extrapolate_ghost_vertices(r);
  const auto src = b.iblank().view();
  const auto dst = r.iblank().view();
  for_each_index(b.iblank().layout().with_ghosts(), [&](int i, int j, int k) {
    const auto c = m.cell({i, j, k});
    dst(c[0], c[1], c[2]) = src(i, j, k);
  });
  return r;
}

StructuredBlock extract_cells(const StructuredBlock& parent, const IndexBox& cells, std::string name,
                              int index) {
  for (int d = 0; d < 3; ++d)
    if (cells.lo[d] < 0 || cells.hi[d] > parent.cells()[d] || cells.size(d) < 1)
      throw std::invalid_argument(
          fmt::format("extract_cells: cells [{}, {}) x [{}, {}) x [{}, {}) are not a box inside block '{}' "
                      "of {} x {} x {} "
                      "cells",
                      cells.lo[0], cells.hi[0], cells.lo[1], cells.hi[1], cells.lo[2], cells.hi[2],
                      parent.name(), parent.cells()[0], parent.cells()[1], parent.cells()[2]));
  StructuredBlock p(std::move(name), index, {cells.size(0), cells.size(1), cells.size(2)}, parent.source());
  const auto& o = cells.lo;
  const auto px = parent.vertices().view();
  const auto x = p.vertices().view();
  for_each_index(p.vertices().layout().with_ghosts(), [&](int i, int j, int k) {
    for (int c = 0; c < 3; ++c) x(i, j, k, c) = px(i + o[0], j + o[1], k + o[2], c);
  });
  const auto pb = parent.iblank().view();
  const auto b = p.iblank().view();
  for_each_index(p.iblank().layout().with_ghosts(),
                 [&](int i, int j, int k) { b(i, j, k) = pb(i + o[0], j + o[1], k + o[2]); });
  return p;
}

}  // namespace freeflight::grid
