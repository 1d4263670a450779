#pragma once
// A hand-made overset case for the fill tests (no assembly: the stencils are built here). Block A, the
// unit box in 6^3 cells (h = 1/6), far field all round; block B, a box of 6^3 cells of h/2 inside it,
// offset by (1.2, 1.1, 1.3) h so that no weight is trivial. B's outer layer of cells receives from A,
// its inner 4^3 cells solve, and A's cell (2, 2, 2), whose centre lies among B's solving cells,
// receives from B: a two-way coupling. The weights are trilinear over the donors' cell centres (exact on
// these Cartesian boxes). Equal cell counts: on two ranks A goes to rank 0 and B to rank 1.
#include <cmath>
#include <vector>

#include "flow/overset_fill.hpp"
#include "flow_test_grids.hpp"
#include "grid/generators.hpp"
#include "multiblock_test_grids.hpp"

namespace freeflight::flow::testing {

struct CartesianBox {
  Vec3 lo;
  double h;
  int n;
  Vec3 centre(const std::array<int, 3>& c) const {
    return {lo.x + (c[0] + 0.5) * h, lo.y + (c[1] + 0.5) * h, lo.z + (c[2] + 0.5) * h};
  }
};

inline const CartesianBox box_a{{0.0, 0.0, 0.0}, 1.0 / 6.0, 6};
inline const CartesianBox box_b{{1.2 / 6.0, 1.1 / 6.0, 1.3 / 6.0}, 1.0 / 12.0, 6};

// The trilinear stencil of point x in box `d`: base cell and weights[a + 2b + 4c].
inline void stencil_at(const CartesianBox& d, const Vec3& x, std::array<int, 3>& base,
                       std::array<double, 8>& weights) {
  const double xs[3] = {x.x, x.y, x.z}, lo[3] = {d.lo.x, d.lo.y, d.lo.z};
  double f[3];
  for (int e = 0; e < 3; ++e) {
    const double s = (xs[e] - lo[e]) / d.h - 0.5;
    base[e] = int(std::floor(s));
    f[e] = s - base[e];
  }
  for (int n = 0; n < 8; ++n) {
    const int a = n & 1, b = (n >> 1) & 1, c = (n >> 2) & 1;
    weights[std::size_t(n)] = (a ? f[0] : 1 - f[0]) * (b ? f[1] : 1 - f[1]) * (c ? f[2] : 1 - f[2]);
  }
}

inline grid::StructuredBlock cartesian(const CartesianBox& b, const std::string& name, int index) {
  grid::BoxParams p;
  p.lo = b.lo;
  p.hi = {b.lo.x + b.n * b.h, b.lo.y + b.n * b.h, b.lo.z + b.n * b.h};
  p.cells = {b.n, b.n, b.n};
  p.name = name;
  p.index = index;
  return grid::make_box(p);
}

inline bool b_receives(const std::array<int, 3>& c) {
  for (int d = 0; d < 3; ++d)
    if (c[d] == 0 || c[d] == box_b.n - 1) return true;
  return false;
}

inline constexpr std::array<int, 3> a_receiver{2, 2, 2};

// The two blocks with their iblank set, no block-to-block interfaces.
inline CutCase two_box_case() {
  CutCase c;
  c.grids.push_back(cartesian(box_a, "A", 0));
  c.grids.push_back(cartesian(box_b, "B", 1));
  c.grids[0].iblank()(a_receiver[0], a_receiver[1], a_receiver[2]) = grid::iblank_fringe;
  for_each_index(IndexBox{{0, 0, 0}, {6, 6, 6}}, [&](int i, int j, int k) {
    if (b_receives({i, j, k})) c.grids[1].iblank()(i, j, k) = grid::iblank_fringe;
  });
  c.boundaries.push_back(all_round(BcKind::farfield, {6, 6, 6}));
  c.boundaries.push_back(all_round(BcKind::overset, {6, 6, 6}));
  c.cells = {{6, 6, 6}, {6, 6, 6}};
  return c;
}

// Every receiver of the case (global block indices, as an assembly would list them).
inline std::vector<RunReceiver> two_box_receivers() {
  std::vector<RunReceiver> out;
  for_each_index(IndexBox{{0, 0, 0}, {6, 6, 6}}, [&](int i, int j, int k) {
    if (!b_receives({i, j, k})) return;
    RunReceiver r;
    r.block = 1;
    r.cell = {i, j, k};
    r.donor_block = 0;
    stencil_at(box_a, box_b.centre(r.cell), r.base, r.weights);
    out.push_back(r);
  });
  RunReceiver r;
  r.block = 0;
  r.cell = a_receiver;
  r.donor_block = 1;
  stencil_at(box_b, box_a.centre(a_receiver), r.base, r.weights);
  out.push_back(r);
  return out;
}

}  // namespace freeflight::flow::testing
