// The multi-block flow step distributed over the ranks of the run (1, 2, 3: CTest runs this binary
// under each) gives bit for bit the fields and residual norms of one rank stepping every block: the
// halos carry exactly the values a local copy would, and every block's work is the same whoever owns it.
#include <gtest/gtest.h>
#include <omp.h>

#include "../../flow/multiblock_test_grids.hpp"
#include "flow/gas.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

testing::CutCase six_block_ramp() {
  using testing::Piece;
  grid::RampParams rp;
  rp.cells = {40, 16, 2};
  std::vector<Piece> p;
  const int ic[4] = {0, 14, 27, 40}, jc[3] = {0, 7, 16};
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 3; ++a) p.push_back({{{ic[a], jc[b], 0}, {ic[a + 1], jc[b + 1], 2}}});
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  p[4].sign = {-1, -1, 1};
  return testing::cut(grid::make_ramp(rp), p,
                      {BcKind::supersonic_inflow, BcKind::extrapolation, BcKind::tangent_wall,
                       BcKind::extrapolation, BcKind::symmetry, BcKind::symmetry});
}

struct Result {
  std::vector<std::vector<double>> q;       // per local block
  std::vector<std::vector<double>> volume;  // ghost cells' from the connected ghost vertices
  std::array<double, 5> l2{};               // of the last step, over every block of every rank
};

// Every block's residual sums merged over the ranks and added in block order (as coupling reduces them).
std::array<double, 5> global_l2(const parallel::BlockDistribution& d, const StepOutcome& o) {
  std::vector<double> table(d.blocks() * 6, 0.0);
  for (std::size_t i = 0; i < d.local.size(); ++i) {
    for (int c = 0; c < 5; ++c)
      table[d.local[i] * 6 + std::size_t(c)] = o.block_sums[i].sum_sq[std::size_t(c)];
    table[d.local[i] * 6 + 5] = double(o.block_sums[i].cells);
  }
  if (d.ranks > 1) parallel::merge_disjoint(table);
  std::vector<ResidualSums> sums(d.blocks());
  for (std::size_t b = 0; b < d.blocks(); ++b) {
    for (int c = 0; c < 5; ++c) sums[b].sum_sq[std::size_t(c)] = table[b * 6 + std::size_t(c)];
    sums[b].cells = std::int64_t(table[b * 6 + 5]);
  }
  return l2_of(sums);
}

Result run(const testing::CutCase& c, const parallel::BlockDistribution& d, Integrator integ, int steps,
           const OperatorReusePolicy& reuse_policy) {
  const Vec5 w_inf = freestream_primitive(2.5, 0.0, 0.0, gam);
  testing::LocalRun r = testing::set_up(c, d, w_inf, gam);
  Numerics num;
  num.flux.gamma = gam;
  num.limiter = Limiter::minmod;
  StepControls ctl;
  ctl.cfl = 20.0;
  ctl.dt = 0.05;
  ctl.inner = 6;
  if (integ != Integrator::steady) {
    ctl.newton = 2;
    ctl.inner_tolerance = 0.2;  // blocks stop sweeping at different counts: the ranks must still agree
  }
  ctl.reuse = reuse_policy;
  OperatorReuse reuse;  // each block decides from its own data: the same on any rank
  StepState st;
  PhaseTimes times;
  Result out;
  for (int s = 0; s < steps; ++s) {
    const StepOutcome o =
        advance_step(r.blocks, r.halos, num, integ, ctl, w_inf, st, times, {}, nullptr, &reuse);
    EXPECT_FALSE(o.failed);
    out.l2 = global_l2(d, o);
  }
  for (const FlowBlock& fb : r.blocks) {
    out.q.emplace_back(fb.q.storage().begin(), fb.q.storage().end());
    out.volume.emplace_back(fb.metrics.volume.storage().begin(), fb.metrics.volume.storage().end());
  }
  return out;
}

void expect_ranks_agree_with_one(Integrator integ, int steps, const OperatorReusePolicy& reuse = {}) {
  omp_set_num_threads(1);
  const testing::CutCase c = six_block_ramp();
  const parallel::BlockDistribution all = testing::one_rank(c);  // this rank alone steps every block
  const parallel::BlockDistribution mine =
      parallel::distribute_blocks(testing::cell_counts(c), parallel::size(), parallel::rank());
  const Result ref = run(c, all, integ, steps, reuse);
  const Result got = run(c, mine, integ, steps, reuse);
  double mismatches = 0.0;
  for (std::size_t i = 0; i < mine.local.size(); ++i)
    if (got.q[i] != ref.q[mine.local[i]] || got.volume[i] != ref.volume[mine.local[i]]) mismatches += 1.0;
  for (int e = 0; e < 5; ++e)
    if (got.l2[std::size_t(e)] != ref.l2[std::size_t(e)]) mismatches += 1.0;
  EXPECT_EQ(parallel::sum(mismatches), 0.0) << "on " << parallel::size() << " ranks";
  EXPECT_GT(ref.l2[0], 0.0);
}

TEST(FlowRanks, SixBlockRampSteadyIsBitForBitOnAnyRankCount) {
  expect_ranks_agree_with_one(Integrator::steady, 30);
}

TEST(FlowRanks, SixBlockRampBdf2IsBitForBitOnAnyRankCount) {
  expect_ranks_agree_with_one(Integrator::bdf2, 6);
}

// Operator reuse (flow/operator_reuse.hpp) with both its rules: every 3 sub-iterations, or earlier when a
// block's residual stalls (r = 0.9 makes the blocks rebuild at different sub-iterations).
OperatorReusePolicy reuse_policy() {
  OperatorReusePolicy p;
  p.rebuild_every = 3;
  p.rebuild_on_stall = 0.9;
  return p;
}

TEST(FlowRanks, SixBlockRampSteadyWithOperatorReuseIsBitForBitOnAnyRankCount) {
  expect_ranks_agree_with_one(Integrator::steady, 30, reuse_policy());
}

TEST(FlowRanks, SixBlockRampBdf2WithOperatorReuseIsBitForBitOnAnyRankCount) {
  expect_ranks_agree_with_one(Integrator::bdf2, 6, reuse_policy());
}

}  // namespace
}  // namespace freeflight::flow
