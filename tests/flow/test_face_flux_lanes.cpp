// The face-flux kernel runs Roe and Steger-Warming a register of faces at a time (flow/lanes.hpp) and
// the tail of each line one face at a time. Both must be the one-face path (MUSCL states, first order
// where they leave physics, roe_flux or steger_warming_flux) face by face, whatever the line length and
// direction, at collapsed faces and where MUSCL leaves physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/ghosted_array.hpp"
#include "flow/flux_kernel.hpp"
#include "flow/gas.hpp"
#include "flow/muscl.hpp"
#include "flow/roe.hpp"
#include "flow/solver.hpp"
#include "flow/steger_warming.hpp"
#include "flow_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

Vec5 face_flux_one_by_one(const GhostedArray<double>& w, const GhostedArray<double>& area,
                          const GhostedArray<double>& g, int d, int i, int j, int k, Limiter lim,
                          const FluxParams& prm, long& first_order, Scheme scheme = Scheme::roe) {
  const std::array<int, 3> e{d == 0, d == 1, d == 2};
  const auto state = [&](int s) {
    Vec5 v;
    for (int c = 0; c < 5; ++c) v[c] = w(i + s * e[0], j + s * e[1], k + s * e[2], c);
    return v;
  };
  const Vec5 wll = state(-2), wl = state(-1), wr = state(0), wrr = state(1);
  Vec5 left = reconstruct(wll, wl, wr, lim), right = reconstruct(wrr, wr, wl, lim);
  if (!(left[p_rho] > 0.0 && left[p_p] > 0.0 && right[p_rho] > 0.0 && right[p_p] > 0.0)) {
    left = wl;
    right = wr;
    ++first_order;
  }
  const Face f{{area(i, j, k, 0), area(i, j, k, 1), area(i, j, k, 2)}, g(i, j, k)};
  return scheme == Scheme::roe ? roe_flux(left, right, f, prm) : steger_warming_flux(left, right, f, prm);
}

// Every face of an ni x 3 x 2 block's direction d by the kernel equals the one-face path to the bit.
void check_lanes(int ni, int d, Limiter lim, Scheme scheme) {
  const std::array<int, 3> n{ni, 3, 2};
  std::array<int, 3> nf = n;
  nf[d] += 1;
  std::mt19937 rng(1234u + unsigned(ni) * 7u + unsigned(d));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  GhostedArray<double> w(n, 2, 5), area(nf, 2, 3), g(nf, 2, 1), flux(nf, 2, 5);
  // Physical states, with runs of near-vacuum cells whose densities and pressures vary by factors of 100:
  // differences far below van Albada's epsilon^(1/2) give central slopes, and MUSCL leaves physics there.
  for_each_index(w.layout().with_ghosts(), [&](int i, int j, int k) {
    // Runs of three near-vacuum cells and two dense ones along d.
    const int along = (d == 0 ? i : (d == 1 ? j : k)) + 2;
    const bool thin = along % 5 < 3;
    const auto vacuum = [&] { return 1e-6 * (5.05 + 4.95 * u(rng)); };
    w(i, j, k, p_rho) = thin ? vacuum() : 1.0 + 0.5 * u(rng);
    w(i, j, k, p_u) = 0.8 * u(rng);
    w(i, j, k, p_v) = 0.4 * u(rng);
    w(i, j, k, p_w) = 0.4 * u(rng);
    w(i, j, k, p_p) = thin ? vacuum() : (1.0 + 0.5 * u(rng)) / gam;
    // The two dense cells of a run rushing apart along d: two strong rarefactions between them.
    if (!thin) w(i, j, k, p_u + d) = (along % 5 == 3 ? -3.0 : 3.0) + 0.1 * u(rng);
  });
  int face = 0;
  for_each_index(area.layout().interior(), [&](int i, int j, int k) {
    const bool collapsed = face++ % 7 == 3;  // a polar axis' face
    for (int c = 0; c < 3; ++c) area(i, j, k, c) = collapsed ? 0.0 : u(rng) + (c == d ? 2.0 : 0.0);
    g(i, j, k) = collapsed ? 0.0 : 0.3 * u(rng);
  });
  const FluxParams prm{gam, 0.1};
  const FaceFluxViews v{std::as_const(w).view(), std::as_const(area).view(), std::as_const(g).view(),
                        flux.view(), d};
  face_fluxes(v, scheme, lim, prm, area.layout().interior());
  long first_order = 0, unused = 0, hlle = 0;
  FluxParams roe_only = prm;
  roe_only.positivity_fallback = false;
  for_each_index(area.layout().interior(), [&](int i, int j, int k) {
    const Vec5 want = face_flux_one_by_one(w, area, g, d, i, j, k, lim, prm, first_order, scheme);
    for (int c = 0; c < 5; ++c) {
      EXPECT_EQ(flux(i, j, k, c), want[c]) << "face " << i << "," << j << "," << k << " component " << c;
    }
    hlle += face_flux_one_by_one(w, area, g, d, i, j, k, lim, roe_only, unused, scheme) != want;
  });
  // The near-vacuum runs beside dense cells moving apart: some faces take the positivity fallback's HLLE.
  if (scheme == Scheme::roe && area.layout().interior().count() > 20) {
    EXPECT_GT(hlle, 0) << "no face took the positivity fallback: its lanes went untested";
  }
  // (minmod keeps every state between its neighbours: it never leaves physics.)
  if (lim == Limiter::van_albada && area.layout().interior().count() > 20) {
    EXPECT_GT(first_order, 0) << "no face fell back to first order: the fallback went untested";
  }
}

class RoeLanes : public ::testing::TestWithParam<std::tuple<int, int, Limiter>> {};
TEST_P(RoeLanes, EveryFaceIsTheOneFacePath) {
  const auto [ni, d, lim] = GetParam();
  check_lanes(ni, d, lim, Scheme::roe);
}
INSTANTIATE_TEST_SUITE_P(
    LineLengthsDirectionsLimiters, RoeLanes,
    ::testing::Combine(::testing::Values(1, 2, 3, 5, 8, 9, 13), ::testing::Values(0, 1, 2),
                       ::testing::Values(Limiter::van_albada, Limiter::minmod, Limiter::first_order)));

class StegerWarmingLanes : public ::testing::TestWithParam<std::tuple<int, int, Limiter>> {};
TEST_P(StegerWarmingLanes, EveryFaceIsTheOneFacePath) {
  const auto [ni, d, lim] = GetParam();
  check_lanes(ni, d, lim, Scheme::steger_warming);
}
INSTANTIATE_TEST_SUITE_P(LineLengthsDirectionsLimiters, StegerWarmingLanes,
                         ::testing::Combine(::testing::Values(1, 3, 8, 13), ::testing::Values(0, 1, 2),
                                            ::testing::Values(Limiter::van_albada, Limiter::first_order)));

}  // namespace
}  // namespace freeflight::flow

namespace freeflight::flow {
namespace {

// assemble_implicit builds the face Jacobians a register of faces at a time along each i-line and the
// line's tail one by one: every stored block must be sw_jacobian of its face's left (A+) or right (A-)
// state, rounded to float, on a perturbed grid with moving faces and line lengths that leave tails.
TEST(FaceJacobianLanes, EveryStoredBlockIsTheOneFaceJacobianRounded) {
  for (const std::array<int, 3> n :
       {std::array<int, 3>{7, 3, 2}, std::array<int, 3>{1, 2, 3}, std::array<int, 3>{9, 1, 1}}) {
    FlowBlock fb;
    fb.grid = testing::perturbed_box(n);
    fb.boundaries = testing::all_round(BcKind::farfield, n);
    initialise_block(fb, freestream_primitive(0.7, 0.1, 0.05, gam), gam);
    std::mt19937 rng(99u + unsigned(n[0]));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for_each_index(fb.w.layout().with_ghosts(), [&](int i, int j, int k) {
      const Vec5 w{1.0 + 0.3 * u(rng), 0.7 * u(rng), 0.3 * u(rng), 0.3 * u(rng), (1.0 + 0.3 * u(rng)) / gam};
      for (int c = 0; c < 5; ++c) fb.w(i, j, k, c) = w[c];
    });
    for (int d = 0; d < 3; ++d)
      for_each_index(fb.gflux[d].layout().interior(),
                     [&](int i, int j, int k) { fb.gflux[d](i, j, k) = 0.2 * u(rng); });
    compute_time_steps(fb, gam, 5.0, 0.0);
    assemble_implicit(fb, gam, 1.0);
    for (int d = 0; d < 3; ++d) {
      const std::array<int, 3> e{d == 0, d == 1, d == 2};
      const ArrayLayout& fl = fb.face_flux[d].layout();
      for_each_index(fl.interior(), [&](int i, int j, int k) {
        Vec5 wl, wr;
        for (int c = 0; c < 5; ++c) {
          wl[c] = fb.w(i - e[0], j - e[1], k - e[2], c);
          wr[c] = fb.w(i, j, k, c);
        }
        const Face f{{fb.metrics.face_area[d](i, j, k, 0), fb.metrics.face_area[d](i, j, k, 1),
                      fb.metrics.face_area[d](i, j, k, 2)},
                     fb.gflux[d](i, j, k)};
        const Block5f want_p = to_single(sw_jacobian(wl, f, gam, +1)),
                      want_m = to_single(sw_jacobian(wr, f, gam, -1));
        const Block5f& got_p = fb.jac_plus[d][fb.jac_faces[d].offset(i, j, k)];
        const Block5f& got_m = fb.jac_minus[d][fb.jac_faces[d].offset(i, j, k)];
        for (int c = 0; c < 5; ++c)
          for (int r = 0; r < 5; ++r) {
            EXPECT_EQ(got_p.col[c][r], want_p.col[c][r])
                << "d " << d << " face " << i << "," << j << "," << k;
            EXPECT_EQ(got_m.col[c][r], want_m.col[c][r])
                << "d " << d << " face " << i << "," << j << "," << k;
          }
      });
    }
  }
}

}  // namespace
}  // namespace freeflight::flow
