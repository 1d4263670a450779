// A uniform stream stays uniform on a wavy grid cut into blocks with turned pieces: the interfaces add
// no error of their own, static or rotating (both blocks of an interface move alike).
#include <gtest/gtest.h>

#include "flow/gas.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"
#include "multiblock_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

double run(Integrator integ, const GridMotion& motion, int steps) {
  using testing::Piece;
  grid::WavyBoxParams wp;
  wp.cells = {10, 9, 6};
  wp.amplitude = 0.05;
  std::vector<Piece> p = {{{{0, 0, 0}, {6, 4, 6}}},
                          {{{6, 0, 0}, {10, 4, 6}}},
                          {{{0, 4, 0}, {6, 9, 6}}},
                          {{{6, 4, 0}, {10, 9, 6}}}};
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  p[2].sign = {-1, -1, 1};
  p[3].axis = {0, 2, 1};
  p[3].sign = {1, 1, -1};
  const std::array<BcKind, 6> far{BcKind::farfield, BcKind::farfield, BcKind::farfield,
                                  BcKind::farfield, BcKind::farfield, BcKind::farfield};
  const testing::CutCase c = testing::cut(grid::make_wavy_box(wp), p, far);
  const Vec5 w_inf = freestream_primitive(0.8, 0.1, 0.05, gam);
  testing::LocalRun r = testing::set_up(c, testing::one_rank(c), w_inf, gam, motion);
  Numerics num;
  num.flux.gamma = gam;
  StepControls ctl;
  ctl.dt = 0.2;
  ctl.cfl = 5.0;
  ctl.newton = 2;
  ctl.inner = 4;
  StepState st;
  PhaseTimes times;
  for (int s = 0; s < steps; ++s)
    EXPECT_FALSE(advance_step(r.blocks, r.halos, num, integ, ctl, w_inf, st, times).failed);
  EXPECT_GT(times.exchange, 0.0);
  const Vec5 q_inf = to_conserved(w_inf, gam);
  double dev = 0.0;
  for (const FlowBlock& fb : r.blocks)
    for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
      for (int m = 0; m < 5; ++m)
        dev = std::max(dev, std::abs(fb.q(i, j, k, m) - q_inf[m]) / (std::abs(q_inf[m]) + 1.0));
    });
  return dev;
}

// Round-off of O(1) fluxes over a few steps, as in test_free_stream.cpp; a wrong ghost (a cell of the
// wrong piece, a turned index) puts an O(1) jump into the residual and fails by ten orders.
TEST(MultiBlockFreeStream, WavyGridCutIntoTurnedPiecesKeepsAUniformStream) {
  const double steady = run(Integrator::steady, {}, 5), bdf2 = run(Integrator::bdf2, {}, 5);
  std::printf("free stream on 4 wavy blocks: steady %.1e, bdf2 %.1e\n", steady, bdf2);
  EXPECT_LT(steady, 1e-12);
  EXPECT_LT(bdf2, 1e-12);
  GridMotion spin;
  spin.omega = {0.1, 0.3, -0.2};
  spin.point = {0.4, 0.5, 0.3};
  spin.velocity = {0.2, 0.0, 0.1};
  EXPECT_LT(run(Integrator::bdf2, spin, 5), 1e-12);
}

}  // namespace
}  // namespace freeflight::flow
