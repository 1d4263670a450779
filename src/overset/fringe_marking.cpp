#include "overset/fringe_marking.hpp"

#include <algorithm>

#include "grid/index_transform.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::overset {

namespace {

constexpr int code_interior = -1;
constexpr int code_physical = -2;  // a physical boundary: its interior mirror image
constexpr int code_overlap = -3;   // an `overlap` patch: no value (it receives itself)

bool interior(const std::array<int, 3>& n, const Cell& c) {
  return c[0] >= 0 && c[0] < n[0] && c[1] >= 0 && c[1] < n[1] && c[2] >= 0 && c[2] < n[2];
}

// The interior cell a physical-boundary ghost mirrors (per direction outside the block; clamped for a
// block thinner than the ghost layers).
Cell mirror_image(const std::array<int, 3>& n, Cell c) {
  for (int d = 0; d < 3; ++d) {
    if (c[d] < 0) c[d] = -c[d] - 1;
    if (c[d] >= n[d]) c[d] = 2 * n[d] - 1 - c[d];
    c[d] = std::clamp(c[d], 0, n[d] - 1);
  }
  return c;
}

// The patch's cells clipped to the block, `depth` layers from its face: inside (depth > 0) or the ghost
// layers outside (depth < 0).
IndexBox patch_layers(const FacePatch& p, const std::array<int, 3>& n, int depth) {
  const int d = grid::side_dir(p.side);
  IndexBox box = p.cells;
  for (int e = 0; e < 3; ++e) {
    box.lo[e] = std::max(box.lo[e], 0);
    box.hi[e] = std::min(box.hi[e], n[e]);
  }
  const bool high = grid::side_is_high(p.side);
  if (depth > 0) {
    box.lo[d] = high ? std::max(0, n[d] - depth) : 0;
    box.hi[d] = high ? n[d] : std::min(n[d], depth);
  } else {
    box.lo[d] = high ? n[d] : depth;
    box.hi[d] = box.lo[d] - depth;
  }
  return box;
}

}  // namespace

CellNeighbours::CellNeighbours(std::span<const OversetGrid> grids,
                               std::span<const grid::BlockInterface> interfaces)
    : m_grids(grids), m_links(grids.size()) {
  const int ng = grid::block_ghosts;
  for (const OversetGrid& og : grids) {
    GhostedArray<int> codes(og.cells(), ng, 1, code_physical);
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) { codes(i, j, k) = code_interior; });
    for (const FacePatch& p : og.overlap)
      for_each_index(patch_layers(p, og.cells(), -ng),
                     [&](int i, int j, int k) { codes(i, j, k) = code_overlap; });
    m_code.push_back(std::move(codes));
  }
  for (const grid::BlockInterface& f : interfaces) {
    if (f.block < 0 || f.block >= int(grids.size()) || f.donor < 0 || f.donor >= int(grids.size())) continue;
    const int d = grid::side_dir(f.side);
    const int out = grid::side_is_high(f.side) ? 1 : -1;
    const auto nd = grids[std::size_t(f.donor)].cells();
    const IndexBox first = grid::first_ghost_layer(f);
    for (int l = 1; l <= ng; ++l) {
      IndexBox layer = first;
      layer.lo[d] += out * (l - 1);
      layer.hi[d] += out * (l - 1);
      for_each_index(layer, [&](int i, int j, int k) {
        Cell c{i, j, k};
        Cell t = f.to_donor.cell(c);
        if (!interior(nd, t)) {
          // A neighbour thinner than the ghost layers: follow the first layer.
          c[std::size_t(d)] -= out * (l - 1);
          t = f.to_donor.cell(c);
        }
        if (!interior(nd, t)) return;
        auto& list = m_links[std::size_t(f.block)];
        m_code[std::size_t(f.block)](i, j, k) = int(list.size());
        list.push_back({f.donor, t});
      });
    }
  }
  m_linked.resize(grids.size());
  for (std::size_t g = 0; g < grids.size(); ++g) {
    std::vector<int>& linked = m_linked[g];
    for (const Link& l : m_links[g])
      if (l.grid != int(g)) linked.push_back(l.grid);
    std::sort(linked.begin(), linked.end());
    linked.erase(std::unique(linked.begin(), linked.end()), linked.end());
  }
}

std::vector<char> KeptByMarks::reusable(const CellNeighbours& nb,
                                        const std::vector<GhostedArray<int>>& now) const {
  const std::size_t n = now.size();
  std::vector<char> same(n, 0), reuse(n, 0);
  if (marks.size() != n || output.size() != n) return reuse;
  for (std::size_t g = 0; g < n; ++g) same[g] = marks[g].storage() == now[g].storage();
  for (std::size_t g = 0; g < n; ++g) {
    const std::vector<int>& linked = nb.linked_grids(int(g));
    reuse[g] =
        same[g] && std::all_of(linked.begin(), linked.end(), [&](int h) { return same[std::size_t(h)]; });
  }
  return reuse;
}

int CellNeighbours::member_value(int h, const Cell& c, const std::vector<GhostedArray<int>>& arr) const {
  const auto n = m_grids[std::size_t(h)].cells();
  if (interior(n, c)) return arr[std::size_t(h)](c[0], c[1], c[2]);
  const auto& codes = m_code[std::size_t(h)];
  if (!codes.layout().with_ghosts().contains(c[0], c[1], c[2])) return invalid_value;
  const int code = codes(c[0], c[1], c[2]);
  if (code == code_overlap) return invalid_value;
  if (code >= 0) {
    const Link& l = m_links[std::size_t(h)][std::size_t(code)];
    return arr[std::size_t(l.grid)](l.cell[0], l.cell[1], l.cell[2]);
  }
  const Cell m = mirror_image(n, c);
  return arr[std::size_t(h)](m[0], m[1], m[2]);
}

std::optional<std::pair<int, Cell>> CellNeighbours::step(int g, Cell c, int d, int s) const {
  const auto n = m_grids[std::size_t(g)].cells();
  c[std::size_t(d)] += s;
  if (interior(n, c)) return std::pair{g, c};
  const auto& codes = m_code[std::size_t(g)];
  if (!codes.layout().with_ghosts().contains(c[0], c[1], c[2])) return std::nullopt;
  const int code = codes(c[0], c[1], c[2]);
  if (code < 0) return std::nullopt;
  const Link& l = m_links[std::size_t(g)][std::size_t(code)];
  return std::pair{l.grid, l.cell};
}

void CellNeighbours::copy_over_interfaces(std::vector<GhostedArray<int>>& arr) const {
  for (std::size_t g = 0; g < m_grids.size(); ++g) {
    const auto& codes = m_code[g];
    for_each_index(codes.layout().with_ghosts(), [&](int i, int j, int k) {
      const int code = codes(i, j, k);
      if (code < 0) return;
      const Link& l = m_links[g][std::size_t(code)];
      arr[g](i, j, k) = arr[std::size_t(l.grid)](l.cell[0], l.cell[1], l.cell[2]);
    });
  }
}

void mark_never_solving(std::span<const OversetGrid> grids, const CellNeighbours& nb, int layers,
                        std::vector<GhostedArray<int>>& marks, KeptByMarks* kept) {
  // Decided on the cut's holes alone (a copy), so that the grid order does not matter.
  std::vector<GhostedArray<int>> result = marks;
  const std::vector<char> reuse = kept ? kept->reusable(nb, marks) : std::vector<char>(grids.size(), 0);
  for (std::size_t g = 0; g < grids.size(); ++g) {
    if (reuse[g]) {
      result[g] = kept->output[g];
      continue;
    }
    const OversetGrid& og = grids[g];
    for_each_index(og.block0.cell_box(), [&](int i, int j, int k) {
      if (marks[g](i, j, k) != mark_field) return;
      if (nb.near(int(g), {i, j, k}, layers,
                  [&](int h, const Cell& t) { return marks[std::size_t(h)](t[0], t[1], t[2]) == mark_hole; }))
        result[g](i, j, k) = mark_forced;
    });
    for (const FacePatch& p : og.overlap)
      for_each_index(patch_layers(p, og.cells(), layers), [&](int i, int j, int k) {
        if (result[g](i, j, k) == mark_field) result[g](i, j, k) = mark_forced;
      });
  }
  if (kept) {
    kept->marks = std::move(marks);
    kept->output = result;
  }
  marks = std::move(result);
}

GhostedArray<int> deep_field_of(std::span<const OversetGrid> grids, const CellNeighbours& nb, int layers,
                                const std::vector<GhostedArray<int>>& marks, int g) {
  GhostedArray<int> deep(grids[std::size_t(g)].cells(), grid::block_ghosts, 1, 0);
  for_each_index(grids[std::size_t(g)].block0.cell_box(), [&](int i, int j, int k) {
    deep(i, j, k) = marks[std::size_t(g)](i, j, k) == mark_field &&
                    !nb.near(g, {i, j, k}, layers, [&](int h, const Cell& t) {
                      return marks[std::size_t(h)](t[0], t[1], t[2]) != mark_field;
                    });
  });
  return deep;
}

std::vector<GhostedArray<int>> deep_field(std::span<const OversetGrid> grids, const CellNeighbours& nb,
                                          int layers, const std::vector<GhostedArray<int>>& marks) {
  std::vector<GhostedArray<int>> deep;
  for (std::size_t g = 0; g < grids.size(); ++g)
    deep.push_back(deep_field_of(grids, nb, layers, marks, int(g)));
  return deep;
}

std::vector<GhostedArray<int>> fringe_iblank(std::span<const OversetGrid> grids, const CellNeighbours& nb,
                                             int layers, const std::vector<GhostedArray<int>>& marks,
                                             KeptByMarks* kept) {
  std::vector<GhostedArray<int>> iblank;
  const std::vector<char> reuse = kept ? kept->reusable(nb, marks) : std::vector<char>(grids.size(), 0);
  for (std::size_t g = 0; g < grids.size(); ++g) {
    if (reuse[g]) {
      iblank.push_back(kept->output[g]);  // before the copy over interfaces, as kept below
      continue;
    }
    iblank.emplace_back(grids[g].cells(), grid::block_ghosts, 1, grid::iblank_active);
    for_each_index(grids[g].block0.cell_box(), [&](int i, int j, int k) {
      const int m = marks[g](i, j, k);
      if (m == mark_field) return;
      const bool receives = m != mark_hole && nb.near(int(g), {i, j, k}, layers, [&](int h, const Cell& t) {
        return marks[std::size_t(h)](t[0], t[1], t[2]) == mark_field;
      });
      iblank[g](i, j, k) = receives ? grid::iblank_fringe : grid::iblank_hole;
    });
  }
  if (kept) {
    kept->marks = marks;
    kept->output = iblank;
  }
  nb.copy_over_interfaces(iblank);
  return iblank;
}

}  // namespace freeflight::overset
