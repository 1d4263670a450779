#include "overset/donor_locator.hpp"

#include <algorithm>

namespace freeflight::overset {

namespace {

// Walk steps before the tree takes over: a donor that moved further than this (in cells) since the
// previous step is cheaper to find in the tree than by walking on.
constexpr int max_walk_steps = 32;

// Box padding relative to the cell's diagonal, so that a point on a face (or within round-off of it) is
// a candidate of both cells; the Newton test then decides with grid::inside_tolerance.
constexpr double box_padding = 1e-9;

}  // namespace

DonorLocator::DonorLocator(const OversetGrid& grid)
    : m_grid(&grid), m_axes(grid::rectilinear_axes(grid.block0, grid.metrics0)) {
  if (m_axes) {
    for (int d = 0; d < 3; ++d) {
      const std::vector<double>& line = m_axes->vertex[std::size_t(d)];
      const double pad = box_padding * (line.back() - line.front());
      m_bounds.lo[d] = line.front() - pad;
      m_bounds.hi[d] = line.back() + pad;
    }
    return;
  }
  const auto n = grid.cells();
  std::vector<Box3> boxes;
  boxes.reserve(std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]));
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        Box3 b;
        for (const Vec3& v : grid::cell_corners(grid.block0, {i, j, k})) b.include(v);
        const double pad = box_padding * norm(b.hi - b.lo);
        for (int d = 0; d < 3; ++d) {
          b.lo[d] -= pad;
          b.hi[d] += pad;
        }
        boxes.push_back(b);
      }
  m_tree = BoxTree(boxes);
  m_bounds = m_tree.bounds();
}

std::optional<grid::CellHit> DonorLocator::search_tree(const Vec3& p) const {
  const auto n = m_grid->cells();
  // The lowest flat index among the cells containing p: the answer must not depend on the tree's order.
  int best = -1;
  grid::CellHit hit;
  m_tree.for_each_containing(p, [&](int id) {
    if (best >= 0 && id > best) return false;
    const std::array<int, 3> c{id % n[0], (id / n[0]) % n[1], id / (n[0] * n[1])};
    if (const auto l = grid::locate_in_cell(m_grid->block0, c, p)) {
      best = id;
      hit = {c, *l};
    }
    return false;
  });
  if (best < 0) return std::nullopt;
  return hit;
}

std::optional<grid::CellHit> DonorLocator::containing_cell(const Vec3& p_ref,
                                                           std::optional<std::array<int, 3>> hint) const {
  if (!m_bounds.contains(p_ref)) return std::nullopt;
  if (m_axes) return grid::rectilinear_cell(*m_axes, p_ref);
  std::optional<grid::CellHit> hit;
  if (hint) hit = grid::walk_to_cell(m_grid->block0, p_ref, *hint, max_walk_steps);
  if (!hit) hit = search_tree(p_ref);
  return hit;
}

grid::InterpolationStencil DonorLocator::stencil(const Vec3& p_ref, const grid::CellHit& hit) const {
  if (m_axes) return grid::rectilinear_stencil(*m_axes, p_ref);
  return grid::interpolation_stencil(m_grid->metrics0, p_ref, hit.cell, hit.local);
}

std::optional<grid::CellLocation> DonorLocator::locate(const Vec3& p_ref,
                                                       std::optional<std::array<int, 3>> hint) const {
  const std::optional<grid::CellHit> hit = containing_cell(p_ref, hint);
  if (!hit) return std::nullopt;
  grid::CellLocation loc;
  loc.cell = hit->cell;
  loc.local = hit->local;
  loc.stencil = stencil(p_ref, *hit);
  return loc;
}

}  // namespace freeflight::overset
