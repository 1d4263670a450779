#include "grid/cell_locator.hpp"

#include <algorithm>
#include <cmath>

namespace freeflight::grid {

namespace {

// The values at (c + (a, b, c')) of a 3-component array in corner order a + 2b + 4c': one offset
// computation instead of eight (this runs for every walk step and stencil of every receiver).
std::array<Vec3, 8> gather_corners(const GhostedArray<double>& a, const std::array<int, 3>& c) {
  const ArrayLayout& l = a.layout();
  const double* x = a.storage().data() + l.offset(c[0], c[1], c[2]);
  const std::int64_t sj = l.stride_j(), sk = l.stride_k(), sc = l.stride_comp();
  const std::array<std::int64_t, 8> off{0, 1, sj, sj + 1, sk, sk + 1, sk + sj, sk + sj + 1};
  std::array<Vec3, 8> r;
  for (int n = 0; n < 8; ++n) r[n] = {x[off[n]], x[off[n] + sc], x[off[n] + 2 * sc]};
  return r;
}

}  // namespace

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

TrilinearInverse invert_trilinear(const std::array<Vec3, 8>& x, const Vec3& p, const Vec3& start) {
  // The map in monomial form, x(u, v, w) - p = c0 + c1 u + c2 v + c3 w + c4 uv + c5 vw + c6 wu + c7 uvw:
  // half the work per iteration of summing eight shape functions (donor search runs this per receiver).
  const Vec3 c0 = x[0] - p, c1 = x[1] - x[0], c2 = x[2] - x[0], c3 = x[4] - x[0];
  const Vec3 c4 = x[3] - x[2] - x[1] + x[0], c5 = x[6] - x[4] - x[2] + x[0], c6 = x[5] - x[4] - x[1] + x[0];
  const Vec3 c7 = x[7] - x[6] - x[5] - x[3] + x[4] + x[2] + x[1] - x[0];
  Vec3 l = start;
  double previous_step = 0.0;
  for (int it = 0; it < 40; ++it) {
    const double u = l.x, v = l.y, w = l.z;
    const Vec3 r =
        c0 + u * c1 + v * c2 + w * c3 + (u * v) * c4 + (v * w) * c5 + (w * u) * c6 + (u * v * w) * c7;
    const Vec3 d0 = c1 + v * c4 + w * c6 + (v * w) * c7;
    const Vec3 d1 = c2 + u * c4 + w * c5 + (w * u) * c7;
    const Vec3 d2 = c3 + v * c5 + u * c6 + (u * v) * c7;
    // Solve [d0 d1 d2] dl = -r by Cramer's rule (the cofactor rows are the three cross products).
    const Vec3 n12 = cross(d1, d2), n20 = cross(d2, d0), n01 = cross(d0, d1);
    const double det = dot(d0, n12);
    if (!(std::abs(det) > 0.0)) return {l, false};
    const Vec3 dl{-dot(r, n12) / det, -dot(r, n20) / det, -dot(r, n01) / det};
    l += dl;
    // Keep far-away iterates bounded; a point that far out is outside anyway.
    for (int d = 0; d < 3; ++d) l[d] = std::clamp(l[d], -3.0, 4.0);
    const double step = norm(dl);
    if (step < 1e-13) return {l, true};
    // Quadratic convergence: the error left after this step is about K step^2 with K = step / previous^2;
    // stopping when that is below 1e-14 saves the final confirming iteration of the plain test.
    if (step < 1e-6 && previous_step > 0.0 && step * step * step < 1e-14 * previous_step * previous_step)
      return {l, true};
    previous_step = step;
  }
  return {l, false};
}

std::array<Vec3, 8> cell_corners(const StructuredBlock& block, const std::array<int, 3>& c) {
  return gather_corners(block.vertices(), c);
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
  Vec3 guess{0.5, 0.5, 0.5};
  std::array<int, 3> before{-1, -1, -1};  // the cell before c: stepping back to it is a cycle
  for (int step = 0; step < max_steps; ++step) {
    const TrilinearInverse inv = invert_trilinear(cell_corners(block, c), p, guess);
    if (inv.converged && inside_unit_cube(inv.local)) return CellHit{c, inv.local};
    const std::array<int, 3> current = c;
    bool moved = false;
    for (int d = 0; d < 3; ++d) {
      const int s = inv.local[d] < -inside_tolerance ? -1 : (inv.local[d] > 1 + inside_tolerance ? 1 : 0);
      const int next = std::clamp(c[d] + s, 0, n[d] - 1);
      moved = moved || next != c[d];
      // The point's coordinates in the next cell, about: Newton's start there.
      guess[d] = std::clamp(inv.local[d] - (next - c[d]), 0.0, 1.0);
      c[d] = next;
    }
    if (!moved) return std::nullopt;       // pushed against the block boundary: outside, or a curved boundary
    if (c == before) return std::nullopt;  // bouncing between two cells
    before = current;
  }
  return std::nullopt;  // out of steps (a longer cycle, or a far hint)
}

InterpolationStencil interpolation_stencil(const BlockMetrics& metrics, const Vec3& p,
                                           const std::array<int, 3>& cell, const Vec3& local) {
  const auto n = metrics.cells;
  std::array<int, 3> base;
  // Newton's start: the point's place in the dual cell if the cells were uniform.
  Vec3 guess;
  for (int d = 0; d < 3; ++d) {
    base[d] = std::clamp(cell[d] - 1 + (local[d] >= 0.5 ? 1 : 0), -1, n[d] - 1);
    guess[d] = std::clamp(local[d] + 0.5 - (base[d] - cell[d] + 1), 0.0, 1.0);
  }
  InterpolationStencil s;
  // Dual cells visited, to stop a cycle (a fixed array: this runs once per receiver per step).
  constexpr int max_steps = 64;
  std::array<std::array<int, 3>, max_steps> seen;
  int seen_count = 0;
  for (int step = 0; step < max_steps; ++step) {
    const TrilinearInverse inv = invert_trilinear(gather_corners(metrics.cell_centroid, base), p, guess);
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
      guess[d] = std::clamp(inv.local[d] - (next - base[d]), 0.0, 1.0);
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
