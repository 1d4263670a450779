// Einfeldt's positivity fallback for Roe (flow/roe.hpp): the faces it takes, a flux equal to Roe's
// elsewhere, and Einfeldt's 1-2-3 problem (two strong rarefactions, near vacuum between them: Toro's
// test 2), which plain Roe cannot run and the fallback runs to the exact solution.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "flow/gas.hpp"
#include "flow/roe.hpp"
#include "flow/step_phases.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

FluxParams params(bool fallback) {
  FluxParams p;
  p.gamma = gam;
  p.positivity_fallback = fallback;
  return p;
}

const Face unit_x{{1.0, 0.0, 0.0}, 0.0};

TEST(PositivityFallback, RoesFluxWhereTheIntermediateStatesArePositive) {
  // A shock, a contact and a mild expansion: Roe's flux to the bit.
  for (const auto& [wl, wr] : {std::pair<Vec5, Vec5>{{1.0, 0.5, 0.1, 0.0, 1.0}, {0.125, 0.0, 0.0, 0.0, 0.1}},
                               {{1.0, 0.2, 0.0, 0.3, 0.7}, {0.5, 0.2, 0.0, 0.3, 0.7}},
                               {{1.0, -0.3, 0.0, 0.0, 0.7}, {1.0, 0.3, 0.0, 0.0, 0.7}}}) {
    const Vec5 with = roe_flux(wl, wr, unit_x, params(true));
    const Vec5 without = roe_flux(wl, wr, unit_x, params(false));
    for (int c = 0; c < 5; ++c) EXPECT_EQ(with[c], without[c]);
  }
}

TEST(PositivityFallback, HlleAcrossTwoStrongRarefactions) {
  // The 1-2-3 states: Roe's linearised intermediate pressure 0.2 - 1 * 0.75 * 2 < 0.
  const Vec5 wl{1.0, -2.0, 0.0, 0.0, 0.4}, wr{1.0, 2.0, 0.0, 0.0, 0.4};
  const Vec5 f = roe_flux(wl, wr, unit_x, params(true));
  // HLLE with S_L = -s, S_R = s, s = 2 + a (a = sqrt(0.56) is above the Roe average's 1.17): the flux
  // (F_L + F_R) / 2 - s (Q_R - Q_L) / 2, no mass or energy flux by symmetry.
  const double a = std::sqrt(gam * 0.4), s = 2.0 + a;
  const double mom = 0.5 * ((0.4 + 4.0) + (0.4 + 4.0)) - 0.5 * s * (2.0 - (-2.0));
  EXPECT_NEAR(f[0], 0.0, 1e-15);
  EXPECT_NEAR(f[1], mom, 1e-14);
  EXPECT_NEAR(f[4], 0.0, 1e-14);
  const Vec5 roe = roe_flux(wl, wr, unit_x, params(false));
  EXPECT_GT(std::abs(roe[1] - f[1]), 0.1) << "Roe's flux differs";
}

// The exact solution of the 1-2-3 problem at (x - x0) / t = xi: two rarefactions, the star state
// between them at rest.
Vec5 exact_123(double xi) {
  const double rho = 1.0, u = 2.0, p = 0.4, a = std::sqrt(gam * p);
  const double g1 = gam - 1.0, g2 = gam + 1.0;
  const double p_star = p * std::pow(1.0 - 0.5 * g1 * u / a, 2.0 * gam / g1);
  const double rho_star = rho * std::pow(p_star / p, 1.0 / gam);
  const double a_star = std::sqrt(gam * p_star / rho_star);
  const double x = std::abs(xi), side = xi < 0.0 ? -1.0 : 1.0;
  if (x >= u + a) return {rho, side * u, 0.0, 0.0, p};
  if (x <= a_star) return {rho_star, 0.0, 0.0, 0.0, p_star};
  // Inside the right fan (the left one is its mirror image), Toro (4.56):
  //   u = 2 / (g + 1) (-a + (g - 1) / 2 u_R + xi),  a_fan / a = 2 / (g + 1) - (g - 1) / ((g + 1) a) (u_R -
  //   xi).
  const double uf = 2.0 / g2 * (-a + 0.5 * g1 * u + x);
  const double ratio = 2.0 / g2 - g1 / (g2 * a) * (u - x);
  return {rho * std::pow(ratio, 2.0 / g1), side * uf, 0.0, 0.0, p * std::pow(ratio, 2.0 * gam / g1)};
}

struct Tube {
  bool failed = false;
  double l1_density = 0.0, min_density = 1.0, min_pressure = 1.0;
};

// The 1-2-3 problem on [0, 1] with `cells` cells to t = 0.15, BDF2 at CFL 0.5 of the largest wave speed,
// 4 Newton sub-iterations of 6 sweeps, minmod.
Tube run_123(int cells, bool fallback) {
  grid::BoxParams bp;
  bp.cells = {cells, 1, 1};
  bp.hi = {1.0, 1.0 / cells, 1.0 / cells};
  FlowBlock fb;
  fb.grid = grid::make_box(bp);
  const IndexBox all{{0, 0, 0}, bp.cells};
  fb.boundaries = {{BcKind::extrapolation, Side::imin, all}, {BcKind::extrapolation, Side::imax, all},
                   {BcKind::symmetry, Side::jmin, all},      {BcKind::symmetry, Side::jmax, all},
                   {BcKind::symmetry, Side::kmin, all},      {BcKind::symmetry, Side::kmax, all}};
  const Vec5 left{1.0, -2.0, 0.0, 0.0, 0.4}, right{1.0, 2.0, 0.0, 0.0, 0.4};
  initialise_block(fb, left, gam);
  for (int i = cells / 2; i < cells; ++i) put5(fb.q, i, 0, 0, to_conserved(right, gam));
  std::vector<FlowBlock> blocks;
  blocks.push_back(std::move(fb));
  BlockHalos halos;
  Numerics num;
  num.flux = params(fallback);
  num.limiter = Limiter::minmod;
  StepControls ctl;
  const double t_end = 0.15, dx = 1.0 / cells;
  const int steps = int(std::ceil(t_end / (0.5 * dx / (2.0 + std::sqrt(gam * 0.4)))));
  ctl.dt = t_end / steps;
  ctl.newton = 4;
  ctl.inner = 6;
  StepState st;
  PhaseTimes times;
  Tube out;
  for (int s = 0; s < steps; ++s) {
    const StepOutcome o = advance_step(blocks, halos, num, Integrator::bdf2, ctl, left, st, times);
    if (o.failed) {
      out.failed = true;
      return out;
    }
  }
  const FlowBlock& b = blocks[0];
  for (int i = 0; i < cells; ++i) {
    const Vec5 w = to_primitive(get5(b.q, i, 0, 0), gam);
    const double x = (i + 0.5) * dx;
    out.l1_density += std::abs(w[0] - exact_123((x - 0.5) / t_end)[0]) * dx;
    out.min_density = std::min(out.min_density, w[0]);
    out.min_pressure = std::min(out.min_pressure, w[4]);
  }
  return out;
}

TEST(PositivityFallback, EinfeldtsOneTwoThreeProblemRunsToTheExactSolution) {
  omp_set_num_threads(1);
  EXPECT_TRUE(run_123(200, false).failed) << "plain Roe ran the 1-2-3 problem: the test shows nothing";
  const Tube coarse = run_123(100, true), fine = run_123(200, true);
  ASSERT_FALSE(coarse.failed);
  ASSERT_FALSE(fine.failed);
  EXPECT_GT(fine.min_density, 0.0);
  EXPECT_GT(fine.min_pressure, 0.0);
  // A first-order-in-the-fans error that halves with the cells (rarefactions: L1 error ~ h^(1/2..1)).
  EXPECT_LT(fine.l1_density, 0.03);
  EXPECT_LT(fine.l1_density, 0.8 * coarse.l1_density);
  std::printf(
      "[ 1-2-3 ] density L1 error %.4f (100 cells), %.4f (200 cells); least density %.4f, pressure "
      "%.5f (exact star state 0.02185, 0.00189)\n",
      coarse.l1_density, fine.l1_density, fine.min_density, fine.min_pressure);
}

}  // namespace
}  // namespace freeflight::flow
