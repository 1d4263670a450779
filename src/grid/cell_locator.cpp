#include "grid/cell_locator.hpp"

#include <algorithm>
#include <cmath>

namespace freeflight::grid {

bool inside_unit_cube(const Vec3& l, double tol) {
  for (int d = 0; d < 3; ++d)
    if (!(l[d] >= -tol && l[d] <= 1.0 + tol)) return false;
  return true;
}

std::array<double, 8> trilinear_weights(const Vec3& l) {
  std::array<double, 8> w{};
  for (int n = 0; n < 8; ++n)
    w[n] = ((n & 1) ? l.x : 1 - l.x) * (((n >> 1) & 1) ? l.y : 1 - l.y) * (((n >> 2) & 1) ? l.z : 1 - l.z);
  return w;
}

TrilinearInverse invert_trilinear(const std::array<Vec3, 8>& x, const Vec3& p) {
  Vec3 l{0.5, 0.5, 0.5};
  for (int it = 0; it < 40; ++it) {
    Vec3 r = -p, d0{}, d1{}, d2{};
    for (int n = 0; n < 8; ++n) {
      const int a = n & 1, b = (n >> 1) & 1, c = (n >> 2) & 1;
      const double wa = a ? l.x : 1 - l.x, wb = b ? l.y : 1 - l.y, wc = c ? l.z : 1 - l.z;
      const double sa = a ? 1.0 : -1.0, sb = b ? 1.0 : -1.0, sc = c ? 1.0 : -1.0;
      r += (wa * wb * wc) * x[n];
      d0 += (sa * wb * wc) * x[n];
      d1 += (wa * sb * wc) * x[n];
      d2 += (wa * wb * sc) * x[n];
    }
    // Solve [d0 d1 d2] dl = -r by Cramer's rule.
    const double det = dot(d0, cross(d1, d2));
    if (!(std::abs(det) > 0.0)) return {l, false};
    const Vec3 dl{-dot(r, cross(d1, d2)) / det, -dot(d0, cross(r, d2)) / det, -dot(d0, cross(d1, r)) / det};
    l += dl;
    // Keep far-away iterates bounded; a point that far out is outside anyway.
    for (int d = 0; d < 3; ++d) l[d] = std::clamp(l[d], -3.0, 4.0);
    if (norm(dl) < 1e-13) return {l, true};
  }
  return {l, false};
}

std::array<Vec3, 8> cell_corners(const StructuredBlock& block, const std::array<int, 3>& c) {
  std::array<Vec3, 8> x;
  for (int n = 0; n < 8; ++n)
    x[n] = block.vertex(c[0] + (n & 1), c[1] + ((n >> 1) & 1), c[2] + ((n >> 2) & 1));
  return x;
}

std::optional<Vec3> locate_in_cell(const StructuredBlock& block, const std::array<int, 3>& c, const Vec3& p) {
  const TrilinearInverse inv = invert_trilinear(cell_corners(block, c), p);
  if (inv.converged && inside_unit_cube(inv.local)) return inv.local;
  return std::nullopt;
}

std::optional<CellHit> walk_to_cell(const StructuredBlock& block, const Vec3& p, std::array<int, 3> c,
                                    int max_steps) {
  const auto n = block.cells();
  for (int d = 0; d < 3; ++d) c[d] = std::clamp(c[d], 0, n[d] - 1);
  for (int step = 0; step < max_steps; ++step) {
    const TrilinearInverse inv = invert_trilinear(cell_corners(block, c), p);
    if (inv.converged && inside_unit_cube(inv.local)) return CellHit{c, inv.local};
    bool moved = false;
    for (int d = 0; d < 3; ++d) {
      const int s = inv.local[d] < -inside_tolerance ? -1 : (inv.local[d] > 1 + inside_tolerance ? 1 : 0);
      const int next = std::clamp(c[d] + s, 0, n[d] - 1);
      moved = moved || next != c[d];
      c[d] = next;
    }
    if (!moved) return std::nullopt;  // pushed against the block boundary: outside, or a curved boundary
  }
  return std::nullopt;  // cycling
}

InterpolationStencil interpolation_stencil(const BlockMetrics& metrics, const Vec3& p,
                                           const std::array<int, 3>& cell, const Vec3& local) {
  const auto n = metrics.cells;
  std::array<int, 3> base;
  for (int d = 0; d < 3; ++d) base[d] = std::clamp(cell[d] - 1 + (local[d] >= 0.5 ? 1 : 0), -1, n[d] - 1);
  InterpolationStencil s;
  // Dual cells visited, to stop a cycle (a fixed array: this runs once per receiver per step).
  constexpr int max_steps = 64;
  std::array<std::array<int, 3>, max_steps> seen;
  int seen_count = 0;
  for (int step = 0; step < max_steps; ++step) {
    std::array<Vec3, 8> x;
    for (int m = 0; m < 8; ++m)
      x[m] = metrics.centroid(base[0] + (m & 1), base[1] + ((m >> 1) & 1), base[2] + ((m >> 2) & 1));
    const TrilinearInverse inv = invert_trilinear(x, p);
    s.base = base;
    s.local = inv.local;
    if (inv.converged && inside_unit_cube(inv.local)) break;
    // Cycling between dual cells: keep the last (extrapolating) one.
    if (std::find(seen.begin(), seen.begin() + seen_count, base) != seen.begin() + seen_count) break;
    seen[std::size_t(seen_count++)] = base;
    bool moved = false;
    for (int d = 0; d < 3; ++d) {
      const int st = inv.local[d] < -inside_tolerance ? -1 : (inv.local[d] > 1 + inside_tolerance ? 1 : 0);
      const int next = std::clamp(base[d] + st, -1, n[d] - 1);
      moved = moved || next != base[d];
      base[d] = next;
    }
    if (!moved) break;
  }
  s.weights = trilinear_weights(s.local);
  return s;
}

CellLocator::CellLocator(const StructuredBlock& block, const BlockMetrics& metrics)
    : m_block(&block), m_metrics(&metrics) {}

std::array<int, 3> CellLocator::guess(const Vec3& p) const {
  // Nearest centroid on a coarse lattice of about 8^3 cells.
  const auto n = m_block->cells();
  std::array<int, 3> stride, best{0, 0, 0};
  for (int d = 0; d < 3; ++d) stride[d] = std::max(1, n[d] / 8);
  double best_d2 = 1e300;
  for (int k = stride[2] / 2; k < n[2]; k += stride[2])
    for (int j = stride[1] / 2; j < n[1]; j += stride[1])
      for (int i = stride[0] / 2; i < n[0]; i += stride[0]) {
        const double d2 = norm2(m_metrics->centroid(i, j, k) - p);
        if (d2 < best_d2) {
          best_d2 = d2;
          best = {i, j, k};
        }
      }
  return best;
}

std::optional<CellHit> CellLocator::exhaustive(const Vec3& p) const {
  const auto n = m_block->cells();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
        for (const Vec3& v : cell_corners(*m_block, {i, j, k}))
          for (int d = 0; d < 3; ++d) {
            lo[d] = std::min(lo[d], v[d]);
            hi[d] = std::max(hi[d], v[d]);
          }
        const double pad = 1e-9 * norm(hi - lo);
        bool in_box = true;
        for (int d = 0; d < 3; ++d) in_box = in_box && p[d] >= lo[d] - pad && p[d] <= hi[d] + pad;
        if (!in_box) continue;
        if (const auto l = locate_in_cell(*m_block, {i, j, k}, p)) return CellHit{{i, j, k}, *l};
      }
  return std::nullopt;
}

std::optional<CellLocation> CellLocator::locate(const Vec3& p, std::optional<std::array<int, 3>> hint) const {
  const auto n = m_block->cells();
  std::optional<CellHit> hit = walk_to_cell(*m_block, p, hint ? *hint : guess(p), n[0] + n[1] + n[2] + 16);
  if (!hit) hit = exhaustive(p);
  if (!hit) return std::nullopt;
  CellLocation loc;
  loc.cell = hit->cell;
  loc.local = hit->local;
  loc.stencil = interpolation_stencil(*m_metrics, p, loc.cell, loc.local);
  return loc;
}

}  // namespace freeflight::grid
