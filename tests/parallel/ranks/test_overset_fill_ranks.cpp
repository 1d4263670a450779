// The hand-made two-box overset case (tests/flow/test_overset_fill_case.hpp) stepped on the ranks of the
// run (1 and 2: CTest runs this binary under each; on 2, block A is on rank 0 and B on rank 1, so every
// stencil travels in the packed messages) gives bit for bit the fields of one rank stepping both blocks.
// The flow is not uniform (a density bump), so the comparison sees the interpolated values.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "../../flow/test_overset_fill_case.hpp"
#include "flow/gas.hpp"
#include "flow/time_stepper.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;

std::vector<std::vector<double>> run(const parallel::BlockDistribution& d, Integrator integ, int steps) {
  const testing::CutCase c = testing::two_box_case();
  const Vec5 w_inf = freestream_primitive(0.6, 0.2, 0.1, gam);
  testing::LocalRun r = testing::set_up(c, d, w_inf, gam);
  for (std::size_t i = 0; i < d.local.size(); ++i) {
    FlowBlock& fb = r.blocks[i];
    const testing::CartesianBox& box = d.local[i] == 0 ? testing::box_a : testing::box_b;
    for_each_index(fb.q.layout().interior(), [&](int a, int b, int k) {
      const Vec3 x = box.centre({a, b, k});
      Vec5 w = w_inf;
      w[p_rho] *= 1.0 + 0.2 * std::exp(-20.0 * (std::pow(x.x - 0.4, 2) + std::pow(x.y - 0.4, 2)));
      put5(fb.q, a, b, k, to_conserved(w, gam));
    });
  }
  OversetFill fill(build_overset_fill_plan(testing::two_box_receivers(), d));
  Numerics num;
  num.flux.gamma = gam;
  StepControls ctl;
  ctl.cfl = 5.0;
  ctl.dt = 0.05;
  ctl.inner = 4;
  if (integ != Integrator::steady) ctl.newton = 2;
  StepState st;
  PhaseTimes times;
  for (int s = 0; s < steps; ++s) {
    const StepOutcome o = advance_step(r.blocks, r.halos, num, integ, ctl, w_inf, st, times, {}, &fill);
    EXPECT_FALSE(o.failed);
  }
  std::vector<std::vector<double>> q;
  for (const FlowBlock& fb : r.blocks) q.emplace_back(fb.q.storage().begin(), fb.q.storage().end());
  return q;
}

void expect_ranks_agree_with_one(Integrator integ, int steps) {
  omp_set_num_threads(1);
  const testing::CutCase c = testing::two_box_case();
  const parallel::BlockDistribution all = testing::one_rank(c);
  const parallel::BlockDistribution mine =
      parallel::distribute_blocks(testing::cell_counts(c), parallel::size(), parallel::rank());
  // On two ranks every stencil crosses: A (rank 0) and B (rank 1) exchange one message each way.
  if (parallel::size() == 2) {
    EXPECT_EQ(build_overset_fill_plan(testing::two_box_receivers(), mine).peers.size(), 1u);
  }
  const auto ref = run(all, integ, steps);
  const auto got = run(mine, integ, steps);
  double mismatches = 0.0;
  for (std::size_t i = 0; i < mine.local.size(); ++i)
    if (got[i] != ref[mine.local[i]]) mismatches += 1.0;
  EXPECT_EQ(parallel::sum(mismatches), 0.0) << "on " << parallel::size() << " ranks";
  // The receivers moved with the flow: the fill did something to compare.
  EXPECT_NE(ref[1], run(all, integ, 0)[1]);
}

// Fresh cells both ways (B's from A, A's from B, one without a donor) after a BDF2 step: every level
// travels in the 15-double messages and lands as one rank computes it.
std::vector<std::vector<double>> fresh_levels(const parallel::BlockDistribution& d) {
  const testing::CutCase c = testing::two_box_case();
  const Vec5 w_inf = freestream_primitive(0.6, 0.2, 0.1, gam);
  testing::LocalRun r = testing::set_up(c, d, w_inf, gam);
  for (std::size_t i = 0; i < d.local.size(); ++i) {
    FlowBlock& fb = r.blocks[i];
    const testing::CartesianBox& box = d.local[i] == 0 ? testing::box_a : testing::box_b;
    for_each_index(fb.q.layout().interior(), [&](int a, int b, int k) {
      const Vec3 x = box.centre({a, b, k});
      for (int level = 0; level < 3; ++level) {
        Vec5 w = w_inf;
        w[p_rho] *= 1.0 + 0.1 * level + 0.3 * x.x * x.y;
        put5(level == 0 ? fb.q : level == 1 ? fb.q_n : fb.q_nm1, a, b, k, to_conserved(w, gam));
      }
    });
  }
  std::vector<RunFreshCell> fresh(3);
  fresh[0] = {1, {1, 4, 2}, true, 0, {}, {}};
  for (std::size_t l = 0; l < 2; ++l)
    testing::stencil_at(testing::box_a, testing::box_b.centre(fresh[0].cell) + Vec3{-0.05 * double(l), 0, 0},
                        fresh[0].base[l], fresh[0].weights[l]);
  fresh[1] = {0, {2, 2, 2}, true, 1, {}, {}};
  for (std::size_t l = 0; l < 2; ++l)
    testing::stencil_at(testing::box_b, testing::box_a.centre(fresh[1].cell) + Vec3{0, 0.04 * double(l), 0},
                        fresh[1].base[l], fresh[1].weights[l]);
  fresh[2] = {0, {4, 4, 4}, false, 0, {}, {}};
  initialise_fresh_cells(r.blocks, fresh, d, gam);
  std::vector<std::vector<double>> out;
  for (const FlowBlock& fb : r.blocks)
    for (const GhostedArray<double>* a : {&fb.q, &fb.q_n, &fb.q_nm1, &fb.w})
      out.emplace_back(a->storage().begin(), a->storage().end());
  return out;
}

TEST(OversetFillRanks, FreshCellsAreBitForBitOnAnyRankCount) {
  const testing::CutCase c = testing::two_box_case();
  const parallel::BlockDistribution all = testing::one_rank(c);
  const parallel::BlockDistribution mine =
      parallel::distribute_blocks(testing::cell_counts(c), parallel::size(), parallel::rank());
  const auto ref = fresh_levels(all);
  const auto got = fresh_levels(mine);
  double mismatches = 0.0;
  for (std::size_t i = 0; i < mine.local.size(); ++i)
    for (std::size_t a = 0; a < 4; ++a)
      if (got[4 * i + a] != ref[4 * mine.local[i] + a]) mismatches += 1.0;
  EXPECT_EQ(parallel::sum(mismatches), 0.0) << "on " << parallel::size() << " ranks";
}

TEST(OversetFillRanks, TwoBoxesSteadyIsBitForBitOnAnyRankCount) {
  expect_ranks_agree_with_one(Integrator::steady, 4);
}

TEST(OversetFillRanks, TwoBoxesBdf2IsBitForBitOnAnyRankCount) {
  expect_ranks_agree_with_one(Integrator::bdf2, 3);
}

}  // namespace
}  // namespace freeflight::flow
