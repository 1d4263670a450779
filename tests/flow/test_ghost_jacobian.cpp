// The implicit operator's treatment of boundary ghosts: the ghost-rule Jacobian against finite differences
// of the ghost rule itself (apply_boundaries), and the diagonal block of a cell between two symmetry planes.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/boundary.hpp"
#include "flow/gas.hpp"
#include "flow/solver.hpp"
#include "flow_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

// A smooth, non-uniform subsonic state, so that no two cells (and no component) are alike.
Vec5 varied_state(int i, int j, int k) {
  return {1.0 + 0.1 * std::sin(0.7 * i + 0.3 * j + 0.2 * k), 0.5 + 0.1 * std::cos(0.4 * i - 0.5 * j),
          -0.2 + 0.05 * std::sin(0.9 * j + 0.6 * k), 0.15 + 0.07 * std::cos(0.8 * k + 0.3 * i),
          0.72 + 0.05 * std::sin(0.5 * i + 0.5 * j + 0.5 * k)};
}

Vec5 ghost_q(const FlowBlock& fb, const std::array<int, 3>& g) {
  return to_conserved(get5(fb.w, g[0], g[1], g[2]), gam);
}

// For a wall, symmetry or extrapolation condition on each of the six sides of a perturbed grid whose
// boundary faces move (a non-zero, face-varying grid flux), the first ghost layer's conserved state is
// perturbed through the adjacent cell's conserved state, one component at a time, and compared with the
// columns of ghost_jacobian. Both rules are affine in Q, so central differences are exact but for
// round-off: |Q| eps / h ~ 1e-12 at h = 1e-4; 1e-9 leaves a thousand of margin and catches any wrong
// entry (a missing grid-speed term is 2 a_t ~ 0.1).
TEST(GhostJacobian, MatchesFiniteDifferencesOfTheGhostRule) {
  const std::array<int, 3> n{4, 3, 3};
  for (BcKind kind : {BcKind::tangent_wall, BcKind::symmetry, BcKind::extrapolation}) {
    FlowBlock fb;
    fb.grid = testing::perturbed_box(n);
    fb.boundaries = testing::all_round(kind, n);
    initialise_block(fb, varied_state(0, 0, 0), gam);
    for (int d = 0; d < 3; ++d)
      for_each_index(fb.gflux[d].layout().interior(), [&](int i, int j, int k) {
        fb.gflux[d](i, j, k) = 0.05 * std::sin(1.3 * i + 0.7 * j + 0.4 * k + d) + 0.03;
      });
    for_each_index(fb.grid.cell_box(),
                   [&](int i, int j, int k) { put5(fb.w, i, j, k, varied_state(i, j, k)); });
    for (int s = 0; s < 6; ++s) {
      const Side side = static_cast<Side>(s);
      const int d = side_dir(side);
      const bool high = side_is_high(side);
      const std::array<int, 3> c{high && d == 0 ? n[0] - 1 : 1, high && d == 1 ? n[1] - 1 : 1,
                                 high && d == 2 ? n[2] - 1 : 1};
      std::array<int, 3> cell = c, ghost = c, face = c;
      cell[d] = high ? n[d] - 1 : 0;
      ghost[d] = high ? n[d] : -1;
      face[d] = high ? n[d] : 0;
      Block5 jac;
      ASSERT_TRUE(ghost_jacobian(kind,
                                 outward_face(std::as_const(fb.metrics.face_area[d]).view(),
                                              std::as_const(fb.gflux[d]).view(), face, high),
                                 jac));
      const Vec5 q0 = to_conserved(get5(fb.w, cell[0], cell[1], cell[2]), gam);
      constexpr double h = 1e-4;
      for (int m = 0; m < 5; ++m) {
        Vec5 qp = q0, qm = q0;
        qp[m] += h;
        qm[m] -= h;
        put5(fb.w, cell[0], cell[1], cell[2], to_primitive(qp, gam));
        apply_boundaries(fb, Vec5{}, gam);
        const Vec5 gp = ghost_q(fb, ghost);
        put5(fb.w, cell[0], cell[1], cell[2], to_primitive(qm, gam));
        apply_boundaries(fb, Vec5{}, gam);
        const Vec5 gm = ghost_q(fb, ghost);
        for (int r = 0; r < 5; ++r)
          EXPECT_NEAR(jac(r, m), (gp[r] - gm[r]) / (2.0 * h), 1e-9)
              << to_string(kind) << " " << to_string(side) << " row " << r << " column " << m;
      }
      put5(fb.w, cell[0], cell[1], cell[2], to_primitive(q0, gam));
    }
  }
}

TEST(GhostJacobian, OnlyLocalRulesHaveOne) {
  Block5 jac;
  const OutwardFace f{{0.0, 0.0, 1.0}, 0.1};
  EXPECT_FALSE(ghost_jacobian(BcKind::farfield, f, jac));
  EXPECT_FALSE(ghost_jacobian(BcKind::supersonic_inflow, f, jac));
  EXPECT_FALSE(ghost_jacobian(BcKind::periodic, f, jac));
}

// A grid one cell thick between two flat, parallel symmetry planes (k faces), flow in the plane: the
// reflected ghosts equal the cell, and a perturbation dQ without span momentum is reflected unchanged,
// so the two span faces' terms cancel (A+ + A- G on the high face, A- + A+ G on the low one, the same
// area vector: (A+ - A-)(I - G) dQ = 0). The operator must then act on such dQ exactly as the in-plane
// faces alone do. Holding the ghosts fixed instead leaves |A|_span dQ on the diagonal, of the order of
// (|u| + a) |S_span| -- here as large as the in-plane terms, so the check fails by O(1).
TEST(GhostJacobian, SymmetryPlanesDropOutOfTheDiagonalForInPlanePerturbations) {
  const std::array<int, 3> n{4, 3, 1};
  FlowBlock fb;
  fb.grid = grid::StructuredBlock("slab", 0, n, "test");
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        fb.grid.set_vertex(
            i, j, k, {0.25 * i + 0.04 * std::sin(1.1 * j), 0.3 * j + 0.05 * std::sin(0.9 * i), 0.2 * k});
  grid::extrapolate_ghost_vertices(fb.grid);
  fb.boundaries = testing::all_round(BcKind::farfield, n);
  fb.boundaries[4].kind = BcKind::symmetry;
  fb.boundaries[5].kind = BcKind::symmetry;
  const Vec5 w_inf = freestream_primitive(0.6, 0.2, 0.0, gam);
  initialise_block(fb, w_inf, gam);
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    Vec5 w = varied_state(i, j, k);
    w[p_w] = 0.0;
    put5(fb.w, i, j, k, w);
  });
  apply_boundaries(fb, w_inf, gam);
  compute_time_steps(fb, gam, 5.0, 0.0);
  assemble_implicit(fb, gam, 1.0);

  const Vec5 dq{0.3, -0.2, 0.5, 0.0, 0.7};
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    Block5 in_plane = (fb.metrics.volume(i, j, k) / fb.dt(i, j, k)) * Block5::identity();
    for (int d = 0; d < 2; ++d) {
      const ArrayLayout& fl = fb.jac_faces[d];
      const int ip = i + (d == 0), jp = j + (d == 1);
      in_plane = in_plane + to_double(fb.jac_plus[d][fl.offset(ip, jp, k)]) -
                 to_double(fb.jac_minus[d][fl.offset(i, j, k)]);
    }
    const Vec5 want = in_plane * dq;
    const Vec5 got = inverse(to_double(fb.diag[fb.diag_cells.offset(i, j, k)])) * dq;
    double scale = 0.0;
    for (int c = 0; c < 5; ++c) scale = std::max(scale, std::abs(want[c]));
    // The blocks are stored in single precision: the inverse and its re-inversion carry ~1e-6 relative.
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(got[c], want[c], 1e-4 * scale) << i << " " << j << " comp " << c;
  });
}

}  // namespace
}  // namespace freeflight::flow
