#include "grid/cell_locator.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace freeflight::grid {

namespace {

// Tolerance on local coordinates for "inside": points on a shared face belong to either cell.
constexpr double inside_tol = 1e-10;

bool inside_unit(const Vec3& l) {
  for (int d = 0; d < 3; ++d)
    if (!(l[d] >= -inside_tol && l[d] <= 1.0 + inside_tol)) return false;
  return true;
}

}  // namespace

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

CellLocator::CellLocator(const StructuredBlock& block, const BlockMetrics& metrics)
    : m_block(&block), m_metrics(&metrics) {}

std::optional<Vec3> CellLocator::inside_cell(const Vec3& p, const std::array<int, 3>& c) const {
  std::array<Vec3, 8> x;
  for (int n = 0; n < 8; ++n)
    x[n] = m_block->vertex(c[0] + (n & 1), c[1] + ((n >> 1) & 1), c[2] + ((n >> 2) & 1));
  const TrilinearInverse inv = invert_trilinear(x, p);
  if (inv.converged && inside_unit(inv.local)) return inv.local;
  return std::nullopt;
}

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

std::optional<std::array<int, 3>> CellLocator::walk(const Vec3& p, std::array<int, 3> c) const {
  const auto n = m_block->cells();
  const int max_steps = n[0] + n[1] + n[2] + 16;
  for (int step = 0; step < max_steps; ++step) {
    std::array<Vec3, 8> x;
    for (int m = 0; m < 8; ++m)
      x[m] = m_block->vertex(c[0] + (m & 1), c[1] + ((m >> 1) & 1), c[2] + ((m >> 2) & 1));
    const TrilinearInverse inv = invert_trilinear(x, p);
    if (inv.converged && inside_unit(inv.local)) return c;
    bool moved = false;
    for (int d = 0; d < 3; ++d) {
      const int s = inv.local[d] < -inside_tol ? -1 : (inv.local[d] > 1 + inside_tol ? 1 : 0);
      const int next = std::clamp(c[d] + s, 0, n[d] - 1);
      moved = moved || next != c[d];
      c[d] = next;
    }
    if (!moved) return std::nullopt;  // pushed against the block boundary: outside, or a curved boundary
  }
  return std::nullopt;  // cycling
}

std::optional<std::array<int, 3>> CellLocator::exhaustive(const Vec3& p) const {
  std::optional<std::array<int, 3>> found;
  const auto n = m_block->cells();
  for (int k = 0; k < n[2] && !found; ++k)
    for (int j = 0; j < n[1] && !found; ++j)
      for (int i = 0; i < n[0] && !found; ++i) {
        Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
        for (int m = 0; m < 8; ++m) {
          const Vec3 v = m_block->vertex(i + (m & 1), j + ((m >> 1) & 1), k + ((m >> 2) & 1));
          for (int d = 0; d < 3; ++d) {
            lo[d] = std::min(lo[d], v[d]);
            hi[d] = std::max(hi[d], v[d]);
          }
        }
        const double pad = 1e-9 * norm(hi - lo);
        bool in_box = true;
        for (int d = 0; d < 3; ++d) in_box = in_box && p[d] >= lo[d] - pad && p[d] <= hi[d] + pad;
        if (in_box && inside_cell(p, {i, j, k})) found = std::array<int, 3>{i, j, k};
      }
  return found;
}

InterpolationStencil CellLocator::stencil(const Vec3& p, const std::array<int, 3>& cell,
                                          const Vec3& local) const {
  const auto n = m_block->cells();
  std::array<int, 3> base;
  for (int d = 0; d < 3; ++d) base[d] = std::clamp(cell[d] - 1 + (local[d] >= 0.5 ? 1 : 0), -1, n[d] - 1);
  InterpolationStencil s;
  std::set<std::array<int, 3>> seen;
  for (int step = 0; step < 64; ++step) {
    std::array<Vec3, 8> x;
    for (int m = 0; m < 8; ++m)
      x[m] = m_metrics->centroid(base[0] + (m & 1), base[1] + ((m >> 1) & 1), base[2] + ((m >> 2) & 1));
    const TrilinearInverse inv = invert_trilinear(x, p);
    s.base = base;
    s.local = inv.local;
    if (inv.converged && inside_unit(inv.local)) break;
    if (!seen.insert(base).second) break;  // cycling between dual cells: keep the last (extrapolating) one
    bool moved = false;
    for (int d = 0; d < 3; ++d) {
      const int st = inv.local[d] < -inside_tol ? -1 : (inv.local[d] > 1 + inside_tol ? 1 : 0);
      const int next = std::clamp(base[d] + st, -1, n[d] - 1);
      moved = moved || next != base[d];
      base[d] = next;
    }
    if (!moved) break;
  }
  s.weights = trilinear_weights(s.local);
  return s;
}

std::optional<CellLocation> CellLocator::locate(const Vec3& p, std::optional<std::array<int, 3>> hint) const {
  const auto n = m_block->cells();
  std::array<int, 3> start = hint ? *hint : guess(p);
  for (int d = 0; d < 3; ++d) start[d] = std::clamp(start[d], 0, n[d] - 1);
  std::optional<std::array<int, 3>> cell = walk(p, start);
  if (!cell) cell = exhaustive(p);
  if (!cell) return std::nullopt;
  CellLocation loc;
  loc.cell = *cell;
  loc.local = *inside_cell(p, *cell);
  loc.stencil = stencil(p, loc.cell, loc.local);
  return loc;
}

}  // namespace freeflight::grid
