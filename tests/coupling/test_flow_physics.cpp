// Issue 7 §2 and §7 at the level of a run: one sideslip sign for flow and trajectory, one gamma for a
// run, variable-step BDF2 across a restart, and the automatic CFL control of steady runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "coupling/flow_output.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/trajectory_run.hpp"
#include "flow/gas.hpp"
#include "flow/thread_count.hpp"
#include "test_files.hpp"

namespace freeflight::coupling {
namespace {

namespace fs = std::filesystem;
using constants::deg;

// One thread, as `freeflight run` uses by default: on a busy machine the ramp runs below took 6-11 s on
// two threads against 0.4 s on one.
class OneThread {
 public:
  OneThread() : m_saved(flow::thread_count()) { flow::use_threads(1); }
  ~OneThread() { flow::use_threads(m_saved); }
  OneThread(const OneThread&) = delete;
  OneThread& operator=(const OneThread&) = delete;

 private:
  int m_saved;
};

fs::path fresh_dir(const std::string& name) { return test::scratch_dir("ff_test_flow_physics_", name); }

// docs/case-reference.md, both pages: "beta: the stream turns towards +z".
TEST(Sideslip, FlowAndTrajectoryTurnTheStreamTowardsPlusZ) {
  FlowFreestream fs;
  fs.mach = 2.0;
  fs.alpha = 5 * deg;
  fs.beta = 3 * deg;
  const Vec5 w = freestream_state(fs);
  const Vec3 v_traj = free_stream_velocity(2.0, 5 * deg, 3 * deg);
  EXPECT_GT(w[flow::p_w], 0.0);
  EXPECT_NEAR(w[flow::p_w], 2.0 * std::sin(3 * deg), 1e-15);
  EXPECT_EQ(v_traj.x, w[flow::p_u]);
  EXPECT_EQ(v_traj.y, w[flow::p_v]);
  EXPECT_EQ(v_traj.z, w[flow::p_w]);
}

// A box with far field all round: the uniform stream must stay uniform, and the output (pressure, Mach)
// must read it with the run's gamma.
FlowConfig far_field_box(double gamma) {
  FlowConfig cfg;
  cfg.title = "gamma box";
  cfg.freestream.mach = 0.7;
  cfg.freestream.alpha = 4 * deg;
  cfg.freestream.beta = 2 * deg;
  cfg.freestream.gamma = gamma;
  FlowBlockConfig b;
  b.source = BlockSource::box;
  b.box.cells = {6, 5, 4};
  for (int s = 0; s < 6; ++s)
    b.boundaries.push_back(
        {flow::BcKind::farfield, static_cast<flow::Side>(s), IndexBox{{0, 0, 0}, b.box.cells}});
  cfg.blocks.push_back(b);
  cfg.time.steps = 5;
  cfg.output.vtk = false;
  cfg.output.plot3d = false;
  return cfg;
}

// Round-off of O(1) fluxes over five steps: 1e-13 as in tests/flow/test_free_stream.cpp. A second gamma
// anywhere (fluxes 1.4, free stream 1.3) gives a residual of order (1.4 - 1.3) p and fails by 10 orders.
TEST(OneGamma, AGammaOtherThan14IsOneGammaThroughTheRunAndItsOutput) {
  const double gamma = 1.3;
  FlowConfig cfg = far_field_box(gamma);
  cfg.numerics.flux.gamma = 1.4;  // not read: the run's gamma is the free stream's
  RunContext ctx;
  ctx.output_dir = fresh_dir("gamma");
  ctx.quiet = true;
  const FlowResult r = run_flow(cfg, ctx);
  const Vec5 q_inf = flow::to_conserved(freestream_state(cfg.freestream), gamma);
  const flow::FlowBlock& fb = r.blocks[0];
  const GhostedArray<double> out = flow::output_fields(fb, gamma, fb.motion.velocity);
  double dev = 0.0, dev_out = 0.0;
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    for (int c = 0; c < 5; ++c) dev = std::max(dev, std::abs(fb.q(i, j, k, c) - q_inf[c]));
    dev_out = std::max(dev_out, std::abs(out(i, j, k, flow::out_pressure) - 1.0 / gamma));
    dev_out = std::max(dev_out, std::abs(out(i, j, k, flow::out_mach) - 0.7));
  });
  EXPECT_LT(dev, 1e-13);
  EXPECT_LT(dev_out, 1e-13);
  EXPECT_LT(r.last_l2[0] + r.last_l2[4], 1e-12);
}

// The stepper refuses a gamma never set and a far field no gas has; a far field other than the reference
// state (a free flight's 1976 air at the store's altitude over the release air) is the flow's to take.
// The run keeps one gamma by taking the numerics' from the free stream's (the test above).
TEST(OneGamma, TheStepperRefusesAnUnsetGammaAndANonGasFarField) {
  FlowBlockSet set = build_flow_blocks(far_field_box(1.3));
  std::vector<flow::FlowBlock>& blocks = set.local;
  flow::BlockHalos& halos = set.halos;
  flow::StepState st;
  flow::PhaseTimes times;
  const Vec5 w13 = freestream_state(far_field_box(1.3).freestream);
  flow::Numerics unset;  // gamma never set: NaN
  EXPECT_THROW(flow::evaluate_residual(blocks, halos, unset, w13), std::invalid_argument);
  EXPECT_THROW(flow::advance_step(blocks, halos, unset, flow::Integrator::steady, {}, w13, st, times),
               std::invalid_argument);
  flow::Numerics num;
  num.flux.gamma = 1.3;
  Vec5 vacuum = w13;
  vacuum[0] = 0.0;
  EXPECT_THROW(flow::advance_step(blocks, halos, num, flow::Integrator::steady, {}, vacuum, st, times),
               std::invalid_argument);
  Vec5 nan_p = w13;
  nan_p[4] = std::nan("");
  EXPECT_THROW(flow::evaluate_residual(blocks, halos, num, nan_p), std::invalid_argument);
  EXPECT_NO_THROW(flow::advance_step(blocks, halos, num, flow::Integrator::steady, {}, w13, st, times));
  Vec5 denser = w13;  // 2 % denser air at 1 % more pressure
  denser[0] *= 1.02;
  denser[4] *= 1.01;
  EXPECT_NO_THROW(flow::advance_step(blocks, halos, num, flow::Integrator::steady, {}, denser, st, times));
}

// A BDF2 run whose schedule halves dt at step 4, stopped at step 5 and restarted: the previous step size
// travels in the checkpoint, so the restarted run is the uninterrupted one bit for bit.
TEST(Bdf2VariableStep, RestartAfterAStepChangeIsBitForBit) {
  FlowConfig cfg = far_field_box(1.4);
  cfg.blocks[0].boundaries[2].kind = flow::BcKind::tangent_wall;  // a wall makes the flow unsteady
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.controls.dt = 0.2;
  cfg.time.controls.newton = 2;
  cfg.time.steps = 8;
  flow::ScheduleEntry halve;
  halve.at_step = 4;
  halve.dt = 0.1;
  cfg.time.schedule.push_back(halve);
  RunContext a;
  a.output_dir = fresh_dir("bdf2_a");
  a.quiet = true;
  const FlowResult ra = run_flow(cfg, a);
  FlowConfig half = cfg;
  half.time.steps = 5;
  RunContext b = a;
  b.output_dir = fresh_dir("bdf2_b");
  run_flow(half, b);
  RunContext c = a;
  c.output_dir = fresh_dir("bdf2_c");
  c.restart_from = b.output_dir / "flow.checkpoint";
  const FlowResult rc = run_flow(cfg, c);
  ASSERT_EQ(ra.blocks[0].q.storage().size(), rc.blocks[0].q.storage().size());
  for (std::size_t m = 0; m < ra.blocks[0].q.storage().size(); ++m)
    ASSERT_EQ(ra.blocks[0].q.storage()[m], rc.blocks[0].q.storage()[m]) << m;
  EXPECT_NEAR(ra.time, 3 * 0.2 + 5 * 0.1, 1e-12);
}

// Mach 4 over a 25 deg ramp on a coarse grid, with the CFL schedule of examples/ramp/ramp.toml (10, 40
// from step 20, 200 from step 60): without the control the first steps at CFL 10 leave physics (step 6
// on this grid, step 11 on the example's); with it the run is redone at a cut CFL and converges.
FlowConfig mach4_ramp() {
  FlowConfig cfg;
  cfg.title = "Mach 4, 25 deg ramp";
  cfg.freestream.mach = 4.0;
  FlowBlockConfig b;
  b.source = BlockSource::ramp;
  b.ramp.cells = {60, 16, 2};
  b.ramp.angle = 25 * deg;
  const IndexBox all{{0, 0, 0}, b.ramp.cells};
  using flow::BcKind;
  using flow::Side;
  b.boundaries = {{BcKind::supersonic_inflow, Side::imin, all}, {BcKind::extrapolation, Side::imax, all},
                  {BcKind::tangent_wall, Side::jmin, all},      {BcKind::extrapolation, Side::jmax, all},
                  {BcKind::symmetry, Side::kmin, all},          {BcKind::symmetry, Side::kmax, all}};
  cfg.blocks.push_back(b);
  cfg.time.controls.cfl = 10.0;
  cfg.time.controls.inner = 4;
  flow::ScheduleEntry e1, e2;
  e1.at_step = 20;
  e1.cfl = 40.0;
  e2.at_step = 60;
  e2.cfl = 200.0;
  cfg.time.schedule = {e1, e2};
  cfg.time.steps = 300;
  cfg.time.residual_orders = 6.0;
  cfg.output.vtk = false;
  cfg.output.plot3d = false;
  return cfg;
}

TEST(AutomaticCfl, Mach4Over25DegreeRampFailsWithoutTheControl) {
  const OneThread one;
  FlowConfig cfg = mach4_ramp();
  cfg.time.cfl_control.enabled = false;
  RunContext ctx;
  ctx.output_dir = fresh_dir("m4_off");
  ctx.quiet = true;
  EXPECT_THROW(run_flow(cfg, ctx), RunError);
}

TEST(AutomaticCfl, Mach4Over25DegreeRampConvergesWithTheDefaultControl) {
  const OneThread one;
  RunContext ctx;
  ctx.output_dir = fresh_dir("m4_on");
  ctx.quiet = true;
  const FlowResult r = run_flow(mach4_ramp(), ctx);
  EXPECT_LE(r.residual_drop, 1e-6);
  EXPECT_LT(r.steps, 300);
  std::printf("with the examples' schedule: %ld steps to 6 orders\n", r.steps);
}

// Default settings and no schedule: the deck of a user who only gave the case.
TEST(AutomaticCfl, Mach4Over25DegreeRampConvergesFromTheDefaults) {
  const OneThread one;
  FlowConfig cfg = mach4_ramp();
  cfg.time.controls.cfl = flow::StepControls{}.cfl;
  cfg.time.schedule.clear();
  RunContext ctx;
  ctx.output_dir = fresh_dir("m4_defaults");
  ctx.quiet = true;
  const FlowResult r = run_flow(cfg, ctx);
  EXPECT_LE(r.residual_drop, 1e-6);
  std::printf("from the defaults: %ld steps to 6 orders\n", r.steps);
}

// When cutting cannot save the step the run stops as before (exit 3, checkpoint kept) and the message
// says what to change.
TEST(AutomaticCfl, BelowTheFloorTheMessageSaysWhatToChange) {
  const OneThread one;
  FlowConfig cfg = mach4_ramp();
  cfg.time.cfl_control.min = 8.0;  // one cut from 10 would pass it
  RunContext ctx;
  ctx.output_dir = fresh_dir("m4_floor");
  ctx.quiet = true;
  try {
    run_flow(cfg, ctx);
    FAIL() << "the run should have stopped";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cfl_min = 8"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lower `cfl`"), std::string::npos) << msg;
    EXPECT_TRUE(fs::exists(ctx.output_dir / "flow.checkpoint"));
  }
}

}  // namespace
}  // namespace freeflight::coupling
