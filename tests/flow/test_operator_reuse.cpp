// Implicit operator reuse (flow/operator_reuse.hpp): the decision rules one by one, and the steps that
// use them: the reference path unchanged, the steady ramp converging to the same field, a restart at a
// rebuild point bit for bit, a failed sub-iteration rebuilding, BDF2 rebuilding when c0 or dt changes.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>

#include "flow/gas.hpp"
#include "flow/operator_reuse.hpp"
#include "flow/step_phases.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"
#include "multiblock_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;
using R = BuildReason;

OperatorReusePolicy every(int n, double stall = 0.0) {
  OperatorReusePolicy p;
  p.rebuild_every = n;
  p.rebuild_on_stall = stall;
  return p;
}

OperatorInputs unsteady(double c0, double dt, double pseudo_cfl = 0.0) {
  OperatorInputs in;
  in.unsteady = true;
  in.c0 = c0;
  in.dt = dt;
  in.pseudo_cfl = pseudo_cfl;
  return in;
}

TEST(OperatorReuse, FirstCallBuildsThenEveryNthSubIteration) {
  OperatorReuse r;
  const OperatorInputs in;
  std::vector<R> got;
  for (int s = 0; s < 7; ++s) got.push_back(r.decide(0, 1, every(3), 0, in, 0.0));
  EXPECT_EQ(got, (std::vector<R>{R::first, R::reuse, R::reuse, R::every, R::reuse, R::reuse, R::every}));
  EXPECT_EQ(r.builds(), 3);
  EXPECT_EQ(r.reuses(), 4);
}

TEST(OperatorReuse, BuildsWhenTheBlankingChanges) {
  OperatorReuse r;
  OperatorInputs in;
  in.blanking = 7;
  EXPECT_EQ(r.decide(0, 1, every(100), 0, in, 0.0), R::first);
  EXPECT_EQ(r.decide(0, 1, every(100), 0, in, 0.0), R::reuse);
  in.blanking = 8;
  EXPECT_EQ(r.decide(0, 1, every(100), 0, in, 0.0), R::blanking);
  EXPECT_EQ(r.decide(0, 1, every(100), 0, in, 0.0), R::reuse);
}

TEST(OperatorReuse, BuildsWhenAnUnsteadyCoefficientChanges) {
  OperatorReuse r;
  const OperatorReusePolicy p = every(100);
  EXPECT_EQ(r.decide(0, 1, p, 0, unsteady(1.0, 0.1), 0.0), R::first);  // BDF2's first step: c0 = 1
  EXPECT_EQ(r.decide(0, 1, p, 1, unsteady(1.0, 0.1), 0.0), R::reuse);
  EXPECT_EQ(r.decide(0, 1, p, 0, unsteady(1.5, 0.1), 0.0), R::coefficients);  // then 3/2
  EXPECT_EQ(r.decide(0, 1, p, 1, unsteady(1.5, 0.1), 0.0), R::reuse);
  EXPECT_EQ(r.decide(0, 1, p, 0, unsteady(1.5, 0.2), 0.0), R::coefficients);       // dt
  EXPECT_EQ(r.decide(0, 1, p, 0, unsteady(1.5, 0.2, 5.0), 0.0), R::coefficients);  // pseudo_cfl
  EXPECT_EQ(r.decide(0, 1, p, 0, unsteady(1.5, 0.2, 5.0), 0.0), R::reuse);
}

TEST(OperatorReuse, InvalidateRebuildsEveryBlockAndBlocksDecideAlone) {
  OperatorReuse r;
  OperatorInputs a, b;
  EXPECT_EQ(r.decide(0, 2, every(10), 0, a, 0.0), R::first);
  EXPECT_EQ(r.decide(1, 2, every(10), 0, b, 0.0), R::first);
  b.blanking = 1;  // only block 1's iblank changed
  EXPECT_EQ(r.decide(0, 2, every(10), 0, a, 0.0), R::reuse);
  EXPECT_EQ(r.decide(1, 2, every(10), 0, b, 0.0), R::blanking);
  r.invalidate();
  EXPECT_EQ(r.decide(0, 2, every(10), 0, a, 0.0), R::invalidated);
  EXPECT_EQ(r.decide(1, 2, every(10), 0, b, 0.0), R::invalidated);
  EXPECT_EQ(r.builds(), 5);
  EXPECT_EQ(r.reuses(), 1);
}

// Squared norms go in: r = 0.9 asks each norm to be below 0.81 times the last comparable squared one.
TEST(OperatorReuse, TheStallRuleComparesLikeWithLike) {
  const OperatorReusePolicy p = every(100, 0.9);
  {
    SCOPED_TRACE("steady: first sub-iterations of successive steps");
    OperatorReuse r;
    const OperatorInputs in;
    EXPECT_EQ(r.decide(0, 1, p, 0, in, 1.0), R::first);
    EXPECT_EQ(r.decide(0, 1, p, 0, in, 0.5), R::reuse);   // 0.5 < 0.81
    EXPECT_EQ(r.decide(0, 1, p, 0, in, 0.45), R::stall);  // 0.45 >= 0.405
    EXPECT_EQ(r.decide(0, 1, p, 0, in, 0.3), R::reuse);   // 0.3 < 0.3645
    EXPECT_EQ(r.decide(0, 1, p, 0, in, std::numeric_limits<double>::quiet_NaN()), R::stall);
  }
  {
    SCOPED_TRACE("unsteady: sub-iterations of one step, none against the step before");
    OperatorReuse r;
    const OperatorInputs in = unsteady(1.5, 0.1);
    EXPECT_EQ(r.decide(0, 1, p, 0, in, 1.0), R::first);
    EXPECT_EQ(r.decide(0, 1, p, 1, in, 0.1), R::reuse);
    EXPECT_EQ(r.decide(0, 1, p, 2, in, 0.09), R::stall);  // 0.09 >= 0.081
    EXPECT_EQ(r.decide(0, 1, p, 0, in, 5.0), R::reuse);   // a new step's G: no comparison
    EXPECT_EQ(r.decide(0, 1, p, 1, in, 4.5), R::stall);
  }
}

TEST(OperatorReuse, TheBlankingSignatureSeesOneCell) {
  grid::RampParams rp;
  rp.cells = {6, 4, 2};
  FlowBlock fb;
  fb.grid = grid::make_ramp(rp);
  initialise_block(fb, freestream_primitive(2.0, 0.0, 0.0, gam), gam);
  const std::uint64_t all_active = blanking_signature(fb);
  fb.grid.iblank()(3, 2, 1) = grid::iblank_hole;
  const std::uint64_t one_hole = blanking_signature(fb);
  EXPECT_NE(one_hole, all_active);
  fb.grid.iblank()(3, 2, 1) = grid::iblank_fringe;
  EXPECT_NE(blanking_signature(fb), one_hole);
  fb.grid.iblank()(3, 2, 1) = grid::iblank_active;
  EXPECT_EQ(blanking_signature(fb), all_active);
}

// --- steps with reuse: the ramp (examples/ramp's set-up, small) ---------------------------------------

const std::array<BcKind, 6> ramp_bcs{BcKind::supersonic_inflow, BcKind::extrapolation, BcKind::tangent_wall,
                                     BcKind::extrapolation,     BcKind::symmetry,      BcKind::symmetry};

testing::CutCase ramp_case(std::vector<testing::Piece> pieces = {{{{0, 0, 0}, {40, 16, 2}}}}) {
  grid::RampParams p;
  p.cells = {40, 16, 2};
  return testing::cut(grid::make_ramp(p), pieces, ramp_bcs);
}

const Vec5 w_inf = freestream_primitive(2.5, 0.0, 0.0, gam);

Numerics ramp_numerics() {
  Numerics num;
  num.flux.gamma = gam;
  num.limiter = Limiter::minmod;
  return num;
}

StepControls ramp_controls(const OperatorReusePolicy& policy, double update_limit = 0.0) {
  StepControls ctl;
  ctl.cfl = 20.0;
  ctl.inner = 6;
  ctl.reuse = policy;
  ctl.update_limit = update_limit;
  return ctl;
}

double norm_sum(const std::array<double, 5>& l2) { return l2[0] + l2[1] + l2[2] + l2[3] + l2[4]; }

struct Converged {
  long steps = 0;
  PhaseTimes times;
  std::vector<FlowBlock> blocks;
};

Converged converge(const OperatorReusePolicy& policy, double orders, double update_limit = 0.0) {
  const testing::CutCase c = ramp_case();
  testing::LocalRun run = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  const Numerics num = ramp_numerics();
  const StepControls ctl = ramp_controls(policy, update_limit);
  StepState st;
  OperatorReuse reuse;
  Converged out;
  double first = 0.0;
  for (long s = 0; s < 5000; ++s) {
    const StepOutcome o = advance_step(run.blocks, run.halos, num, Integrator::steady, ctl, w_inf, st,
                                       out.times, {}, nullptr, &reuse);
    EXPECT_FALSE(o.failed);
    if (o.failed) break;
    if (s == 0) first = norm_sum(o.l2);
    out.steps = s + 1;
    if (norm_sum(o.l2) < std::pow(10.0, -orders) * first) break;
  }
  out.blocks = std::move(run.blocks);
  return out;
}

// max over cells of |Q_a - Q_b| / (|Q_b| + 1)
double max_difference(const FlowBlock& a, const FlowBlock& b) {
  double dev = 0.0;
  for_each_index(a.grid.cell_box(), [&](int i, int j, int k) {
    for (int c = 0; c < 5; ++c)
      dev = std::max(dev, std::abs(a.q(i, j, k, c) - b.q(i, j, k, c)) / (std::abs(b.q(i, j, k, c)) + 1.0));
  });
  return dev;
}

TEST(OperatorReuseRamp, RebuildEveryOneIsTheReferencePathBitForBit) {
  omp_set_num_threads(1);
  const testing::CutCase c = ramp_case();
  testing::LocalRun a = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  testing::LocalRun b = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  const Numerics num = ramp_numerics();
  const StepControls ctl = ramp_controls(every(1, 0.0));
  StepState sa, sb;
  PhaseTimes ta, tb;
  OperatorReuse reuse;
  for (int s = 0; s < 20; ++s) {
    advance_step(a.blocks, a.halos, num, Integrator::steady, ctl, w_inf, sa, ta);
    advance_step(b.blocks, b.halos, num, Integrator::steady, ctl, w_inf, sb, tb, {}, nullptr, &reuse);
  }
  EXPECT_EQ(a.blocks[0].q.storage(), b.blocks[0].q.storage());
  EXPECT_EQ(tb.operator_builds, 20);
  EXPECT_EQ(tb.operator_reuses, 0);
  omp_set_num_threads(omp_get_num_procs());
}

TEST(OperatorReuseRamp, ConvergesToTheSameFieldWithAnyRebuildRule) {
  omp_set_num_threads(1);
  // 11 orders: the fields then differ by the iteration error, measured ~1e-11; 1e-9 leaves room for
  // another path to 11 orders, and is far below any discretisation effect (~1e-3).
  const double orders = 11.0, tol = 1e-9;
  const Converged ref = converge(every(1), orders);
  struct Variant {
    const char* name;
    OperatorReusePolicy policy;
    double update_limit;
  };
  // Measured on this ramp at CFL 20 (206 steps rebuilding every sub-iteration): every 3: 208 steps; every
  // 5 with no stall rule fails at step 3 (the impulsive start's operator, linearised at the free stream,
  // serves too long: a run's automatic CFL control redoes such a step with a fresh operator); every 5
  // with the stall rule r = 1: 211 steps, 43 builds; every 100 with r = 0.98: 210 steps, 6 builds.
  const Variant variants[] = {{"every 3", every(3), 0.0},
                              {"every 5, stall 1", every(5, 1.0), 0.0},
                              {"every 100, stall 0.98", every(100, 0.98), 0.0},
                              {"every 3, update limit 0.5", every(3), 0.5}};
  std::printf("ramp 40x16x2, steps to %.0f orders: rebuild every sub-iteration %ld\n", orders, ref.steps);
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name);
    const Converged got = converge(v.policy, orders, v.update_limit);
    const double diff = max_difference(got.blocks[0], ref.blocks[0]);
    std::printf("  %-26s %4ld steps, %4ld builds, %4ld reuses; fields differ by %.2e\n", v.name, got.steps,
                got.times.operator_builds, got.times.operator_reuses, diff);
    EXPECT_LT(diff, tol);
    EXPECT_EQ(got.times.operator_builds + got.times.operator_reuses, got.times.sub_iterations);
    EXPECT_GT(got.times.operator_reuses, 0);
    // A weaker preconditioner, not a different solver: measured within 3 % of the steps; 2x is a failure.
    EXPECT_LE(double(got.steps), 2.0 * double(ref.steps));
  }
  omp_set_num_threads(omp_get_num_procs());
}

// The memory is not in the checkpoints: a restarted run builds at its first sub-iteration. Restarted at
// one of the uninterrupted run's rebuild points it is that run bit for bit; restarted elsewhere it is not.
TEST(OperatorReuseRamp, ARestartAtARebuildPointIsBitForBit) {
  omp_set_num_threads(1);
  const testing::CutCase c = ramp_case();
  const Numerics num = ramp_numerics();
  const StepControls ctl = ramp_controls(every(3));
  auto steps = [&](testing::LocalRun& r, StepState& st, OperatorReuse& reuse, int n) {
    PhaseTimes t;
    for (int s = 0; s < n; ++s)
      EXPECT_FALSE(
          advance_step(r.blocks, r.halos, num, Integrator::steady, ctl, w_inf, st, t, {}, nullptr, &reuse)
              .failed);
  };
  auto restarted_after = [&](int first_part) {
    testing::LocalRun a = testing::set_up(c, testing::one_rank(c), w_inf, gam);
    StepState st;
    OperatorReuse before;
    steps(a, st, before, first_part);
    // What a checkpoint carries: Q and the step state; fresh blocks and a fresh memory otherwise.
    testing::LocalRun b = testing::set_up(c, testing::one_rank(c), w_inf, gam);
    b.blocks[0].q.storage() = a.blocks[0].q.storage();
    OperatorReuse after;
    steps(b, st, after, 9 - first_part);
    return b.blocks[0].q.storage();
  };
  testing::LocalRun u = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  StepState su;
  OperatorReuse ru;
  steps(u, su, ru, 9);  // builds at steps 1, 4, 7
  EXPECT_EQ(restarted_after(3), u.blocks[0].q.storage());
  EXPECT_EQ(restarted_after(6), u.blocks[0].q.storage());
  EXPECT_NE(restarted_after(4), u.blocks[0].q.storage());
  omp_set_num_threads(omp_get_num_procs());
}

TEST(OperatorReuseRamp, AFailedSubIterationRebuildsAtTheNextOne) {
  omp_set_num_threads(1);
  const testing::CutCase c = ramp_case();
  testing::LocalRun r = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  const Numerics num = ramp_numerics();
  const StepControls ctl = ramp_controls(every(10));
  StepState st;
  PhaseTimes t;
  OperatorReuse reuse;
  auto step = [&] {
    return advance_step(r.blocks, r.halos, num, Integrator::steady, ctl, w_inf, st, t, {}, nullptr, &reuse);
  };
  EXPECT_FALSE(step().failed);  // builds
  EXPECT_FALSE(step().failed);  // reuses
  const LargeVector<double> good = r.blocks[0].q.storage();
  r.blocks[0].q(5, 5, 0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(step().failed);  // reuses, fails
  r.blocks[0].q.storage() = good;
  EXPECT_FALSE(step().failed);  // builds: the failure invalidated the operator
  EXPECT_EQ(t.operator_builds, 2);
  EXPECT_EQ(t.operator_reuses, 2);
  omp_set_num_threads(omp_get_num_procs());
}

TEST(OperatorReuseRamp, AChangedIblankRebuildsTheBlock) {
  omp_set_num_threads(1);
  const testing::CutCase c = ramp_case();
  testing::LocalRun r = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  const Numerics num = ramp_numerics();
  const StepControls ctl = ramp_controls(every(10));
  StepState st;
  PhaseTimes t;
  OperatorReuse reuse;
  for (int s = 0; s < 3; ++s)
    advance_step(r.blocks, r.halos, num, Integrator::steady, ctl, w_inf, st, t, {}, nullptr, &reuse);
  r.blocks[0].grid.iblank()(20, 10, 0) = grid::iblank_hole;
  advance_step(r.blocks, r.halos, num, Integrator::steady, ctl, w_inf, st, t, {}, nullptr, &reuse);
  r.blocks[0].grid.iblank()(20, 10, 0) = grid::iblank_active;  // the hole becomes a field cell again
  advance_step(r.blocks, r.halos, num, Integrator::steady, ctl, w_inf, st, t, {}, nullptr, &reuse);
  EXPECT_EQ(t.operator_builds, 3);  // steps 1, 4, 5
  EXPECT_EQ(t.operator_reuses, 2);
  omp_set_num_threads(omp_get_num_procs());
}

// BDF2 with 3 sub-iterations a step and an operator allowed to serve 100: step 1 builds (c0 = 1), step 2
// builds (c0 = 3/2), step 3 reuses, step 4 builds (the schedule's dt, and c0 of the step ratio 0.8), step 5
// builds (c0 = 3/2 again at equal steps), step 6 reuses.
TEST(OperatorReuseBdf2, BuildsWhenC0OrDtChanges) {
  omp_set_num_threads(1);
  const testing::CutCase c = ramp_case();
  testing::LocalRun r = testing::set_up(c, testing::one_rank(c), w_inf, gam);
  const Numerics num = ramp_numerics();
  StepControls base = ramp_controls(every(100));
  base.dt = 0.05;
  base.newton = 3;
  const std::vector<ScheduleEntry> schedule = {{4, 0.04, {}, {}, {}, {}, {}, {}}};
  StepState st;
  PhaseTimes t;
  OperatorReuse reuse;
  for (long s = 1; s <= 6; ++s)
    EXPECT_FALSE(advance_step(r.blocks, r.halos, num, Integrator::bdf2, controls_at(base, schedule, s), w_inf,
                              st, t, {}, nullptr, &reuse)
                     .failed);
  EXPECT_EQ(t.operator_builds, 4);
  EXPECT_EQ(t.operator_reuses, 14);
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace
}  // namespace freeflight::flow
