// The ramp cut into blocks by hand (with rotated and flipped pieces) converges to the one-block field,
// in about as many steps: dQ crosses the interfaces between sweeps.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "flow/gas.hpp"
#include "flow/step_phases.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"
#include "multiblock_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

const std::array<BcKind, 6> ramp_bcs{BcKind::supersonic_inflow, BcKind::extrapolation, BcKind::tangent_wall,
                                     BcKind::extrapolation,     BcKind::symmetry,      BcKind::symmetry};

grid::StructuredBlock small_ramp() {
  grid::RampParams p;
  p.cells = {40, 16, 2};
  return grid::make_ramp(p);
}

struct Converged {
  long steps = 0;
  double drop = 0.0;
  std::vector<FlowBlock> blocks;
};

double norm_sum(const std::array<double, 5>& l2) { return l2[0] + l2[1] + l2[2] + l2[3] + l2[4]; }

// Steady steps until the residual (sum of the equations' L2) has dropped by `orders` from the first.
Converged converge(testing::LocalRun run, double orders, long max_steps, Limiter lim = Limiter::minmod,
                   double cfl = 20.0) {
  Numerics num;
  num.flux.gamma = gam;
  num.limiter = lim;
  const Vec5 w_inf = freestream_primitive(2.5, 0.0, 0.0, gam);
  StepControls ctl;
  ctl.cfl = cfl;
  ctl.inner = 6;
  StepState st;
  PhaseTimes times;
  Converged c;
  double first = 0.0;
  for (long s = 0; s < max_steps; ++s) {
    const StepOutcome o = advance_step(run.blocks, run.halos, num, Integrator::steady, ctl, w_inf, st, times);
    EXPECT_FALSE(o.failed);
    if (o.failed) break;
    const double r = norm_sum(o.l2);
    if (s == 0) first = r;
    c.steps = s + 1;
    c.drop = r / first;
    if (c.drop < std::pow(10.0, -orders)) break;
  }
  c.blocks = std::move(run.blocks);
  return c;
}

testing::CutCase one_block() { return testing::cut(small_ramp(), {{{{0, 0, 0}, {40, 16, 2}}}}, ramp_bcs); }

// Six pieces: three along i by two along j; piece 1 rotated a quarter turn about k (its i runs along the
// original j, its j against the original i), piece 4 flipped (i and j both reversed).
testing::CutCase six_blocks() {
  using testing::Piece;
  std::vector<Piece> p;
  const int ic[4] = {0, 14, 27, 40}, jc[3] = {0, 7, 16};
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 3; ++a) p.push_back({{{ic[a], jc[b], 0}, {ic[a + 1], jc[b + 1], 2}}});
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  p[4].sign = {-1, -1, 1};
  return testing::cut(small_ramp(), p, ramp_bcs);
}

// max over the original cells of |Q_pieces - Q_one| / (|Q_one| + 1)
double max_difference(const testing::CutCase& cut, const std::vector<FlowBlock>& pieces,
                      const FlowBlock& one) {
  double dev = 0.0;
  for (std::size_t b = 0; b < pieces.size(); ++b)
    for_each_index(pieces[b].grid.cell_box(), [&](int i, int j, int k) {
      const auto o = cut.to_orig[b].cell({i, j, k});
      for (int c = 0; c < 5; ++c) {
        const double ref = one.q(o[0], o[1], o[2], c);
        dev = std::max(dev, std::abs(pieces[b].q(i, j, k, c) - ref) / (std::abs(ref) + 1.0));
      }
    });
  return dev;
}

// Two blocks split along i downstream of the corner, the second turned a quarter about k.
TEST(MultiBlockRamp, TwoBlocksConvergeToTheOneBlockField) {
  omp_set_num_threads(1);
  const Vec5 w_inf = freestream_primitive(2.5, 0.0, 0.0, gam);
  std::vector<testing::Piece> p = {{{{0, 0, 0}, {23, 16, 2}}}, {{{23, 0, 0}, {40, 16, 2}}}};
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  const testing::CutCase c1 = one_block(), c2 = testing::cut(small_ramp(), p, ramp_bcs);
  const Converged one = converge(testing::set_up(c1, testing::one_rank(c1), w_inf, gam), 12.0, 3000);
  const Converged two = converge(testing::set_up(c2, testing::one_rank(c2), w_inf, gam), 12.0, 3000);
  const double diff = max_difference(c2, two.blocks, one.blocks[0]);
  std::printf("ramp 40x16x2 steps to 12 orders: 1 block %ld, 2 blocks %ld; fields differ by %.2e\n",
              one.steps, two.steps, diff);
  EXPECT_LE(double(two.steps), 1.1 * double(one.steps));
  EXPECT_LT(diff, 1e-10);
  omp_set_num_threads(omp_get_num_procs());
}

TEST(MultiBlockRamp, SixBlocksWithTurnedPiecesConvergeToTheOneBlockFieldInAsManySteps) {
  omp_set_num_threads(1);
  const Vec5 w_inf = freestream_primitive(2.5, 0.0, 0.0, gam);
  const testing::CutCase c1 = one_block(), c6 = six_blocks();
  ASSERT_EQ(c6.interfaces.size(), 14u);  // 7 interior faces, two entries each
  // 12 orders: the converged fields then differ by the iteration error, far below the 1e-10 asked.
  const Converged one = converge(testing::set_up(c1, testing::one_rank(c1), w_inf, gam), 12.0, 3000);
  const Converged six = converge(testing::set_up(c6, testing::one_rank(c6), w_inf, gam), 12.0, 3000);
  const double diff = max_difference(c6, six.blocks, one.blocks[0]);
  std::printf("ramp 40x16x2 steps to 12 orders: 1 block %ld, 6 blocks %ld; fields differ by %.2e\n",
              one.steps, six.steps, diff);
  EXPECT_LT(one.drop, 1e-12);
  EXPECT_LT(six.drop, 1e-12);
  EXPECT_LE(double(six.steps), 1.1 * double(one.steps));
  EXPECT_LT(diff, 1e-10);
  omp_set_num_threads(omp_get_num_procs());
}

// Jacobi across blocks: the same pieces in the reverse order give the same fields bit for bit.
TEST(MultiBlockRamp, TheBlockOrderDoesNotChangeTheResult) {
  omp_set_num_threads(1);
  const Vec5 w_inf = freestream_primitive(2.5, 0.0, 0.0, gam);
  using testing::Piece;
  std::vector<Piece> p;
  const int ic[4] = {0, 14, 27, 40}, jc[3] = {0, 7, 16};
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 3; ++a) p.push_back({{{ic[a], jc[b], 0}, {ic[a + 1], jc[b + 1], 2}}});
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  const std::vector<Piece> reversed(p.rbegin(), p.rend());
  const testing::CutCase a = testing::cut(small_ramp(), p, ramp_bcs),
                         b = testing::cut(small_ramp(), reversed, ramp_bcs);
  const Converged ra = converge(testing::set_up(a, testing::one_rank(a), w_inf, gam), 30.0, 25);
  const Converged rb = converge(testing::set_up(b, testing::one_rank(b), w_inf, gam), 30.0, 25);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(ra.blocks[i].q.storage(), rb.blocks[p.size() - 1 - i].q.storage()) << "piece " << i;
  omp_set_num_threads(omp_get_num_procs());
}

// The residual in bands (the inner faces computed while the halos travel, then those near the ghosts) is
// the residual in one pass, bit for bit, on blocks 2 cells thick in k (no inner faces there) and thicker.
TEST(MultiBlockRamp, TheResidualInBandsEqualsTheResidualInOnePass) {
  omp_set_num_threads(1);
  const Vec5 w_inf = freestream_primitive(2.5, 0.0, 0.0, gam);
  const testing::CutCase c6 = six_blocks();
  Converged part = converge(testing::set_up(c6, testing::one_rank(c6), w_inf, gam), 30.0, 20);
  BlockHalos halos(build_halo_plan(HaloKind::cells, c6.cells, c6.interfaces, testing::one_rank(c6)));
  Numerics num;
  num.flux.gamma = gam;
  num.limiter = Limiter::minmod;
  PhaseTimes t;
  update_primitives(part.blocks, gam, t);
  fill_ghosts(part.blocks, halos, w_inf, gam, t);
  double norm = 0.0;
  for (FlowBlock& fb : part.blocks) {
    compute_face_fluxes(fb, num, FaceBand::interior);
    compute_face_fluxes(fb, num, FaceBand::near_ghosts);
    sum_face_fluxes(fb);
    const LargeVector<double> banded = fb.res.storage();
    std::fill(fb.res.storage().begin(), fb.res.storage().end(), 0.0);
    compute_residual(fb, num);
    EXPECT_EQ(banded, fb.res.storage());
    for (double v : banded) norm += std::abs(v);
  }
  EXPECT_GT(norm, 1e-3);  // a field that is not yet converged
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace
}  // namespace freeflight::flow
