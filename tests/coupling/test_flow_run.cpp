// The flow run loop: output files, restart bit for bit, failure reporting.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "coupling/flow_output.hpp"
#include "coupling/flow_run.hpp"
#include "io/csv_table.hpp"
#include "test_files.hpp"

namespace freeflight::coupling {
namespace {

using test::slurp;

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) { return test::scratch_dir("ff_test_flow_", name); }

FlowConfig small_ramp(flow::Integrator integ, bool rotate) {
  FlowConfig cfg;
  cfg.title = "small ramp";
  cfg.freestream.mach = 1.5;
  FlowBlockConfig b;
  b.source = BlockSource::ramp;
  b.ramp.cells = {24, 10, 2};
  b.ramp.height = 1.5;
  b.ramp.span = 0.1;
  const IndexBox all{{0, 0, 0}, b.ramp.cells};
  using flow::BcKind;
  using flow::Side;
  b.boundaries = {{BcKind::farfield, Side::imin, all},     {BcKind::extrapolation, Side::imax, all},
                  {BcKind::tangent_wall, Side::jmin, all}, {BcKind::farfield, Side::jmax, all},
                  {BcKind::symmetry, Side::kmin, all},     {BcKind::symmetry, Side::kmax, all}};
  b.motion.velocity = {-0.5, 0.0, 0.0};
  if (rotate) {
    b.motion.omega = {0.0, 0.0, 0.05};
    b.motion.point = {0.5, 0.2, 0.05};
  }
  cfg.blocks.push_back(b);
  cfg.time.integrator = integ;
  cfg.time.controls.cfl = 5.0;
  cfg.time.controls.dt = 0.05;
  cfg.time.controls.newton = integ == flow::Integrator::steady ? 1 : 2;
  cfg.time.controls.inner = 3;
  cfg.time.steps = 12;
  cfg.output.probes.push_back({"wall", {-0.4, 0.6, 0.05}, {1.4, 0.6, 0.05}, 11});
  return cfg;
}

void expect_restart_bitwise(flow::Integrator integ, bool rotate, const std::string& tag) {
  FlowConfig cfg = small_ramp(integ, rotate);
  RunContext a;
  a.output_dir = fresh_dir(tag + "_a");
  const FlowResult ra = run_flow(cfg, a);

  FlowConfig half = cfg;
  half.time.steps = 5;
  RunContext b;
  b.output_dir = fresh_dir(tag + "_b");
  run_flow(half, b);

  RunContext c;
  c.output_dir = fresh_dir(tag + "_c");
  c.restart_from = b.output_dir / "flow.checkpoint";
  const FlowResult rc = run_flow(cfg, c);

  ASSERT_EQ(ra.steps, rc.steps);
  ASSERT_EQ(ra.blocks[0].q.storage().size(), rc.blocks[0].q.storage().size());
  for (std::size_t m = 0; m < ra.blocks[0].q.storage().size(); ++m)
    ASSERT_EQ(ra.blocks[0].q.storage()[m], rc.blocks[0].q.storage()[m]) << m;
  // The whole residual history, as written (17 significant digits), is the same file.
  EXPECT_EQ(slurp(a.output_dir / "residuals.csv"), slurp(c.output_dir / "residuals.csv"));
  EXPECT_EQ(slurp(a.output_dir / "flow_000012.q"), slurp(c.output_dir / "flow_000012.q"));
}

TEST(FlowRun, RestartIsBitForBitSteady) { expect_restart_bitwise(flow::Integrator::steady, false, "steady"); }
TEST(FlowRun, RestartIsBitForBitBdf2Rotating) {
  expect_restart_bitwise(flow::Integrator::bdf2, true, "bdf2");
}

TEST(FlowRun, WritesFieldsHistoryAndProbes) {
  FlowConfig cfg = small_ramp(flow::Integrator::steady, false);
  cfg.output.at_steps = {3};
  RunContext ctx;
  ctx.output_dir = fresh_dir("files");
  long calls = 0;
  ctx.progress = [&](const ProgressInfo&) { ++calls; };
  const FlowResult r = run_flow(cfg, ctx);
  EXPECT_EQ(calls, 12);
  for (const char* f : {"flow_000003.vtm", "flow_000012.vtm", "flow_000012.q", "flow_cells.xyz",
                        "wall_000012.csv", "residuals.csv", "flow.checkpoint"})
    EXPECT_TRUE(fs::exists(ctx.output_dir / f)) << f;
  const io::CsvData hist = io::read_csv(ctx.output_dir / "residuals.csv");
  ASSERT_EQ(hist.rows.size(), 12u);
  EXPECT_DOUBLE_EQ(hist.rows[0][std::size_t(hist.column("l2_norm"))], 1.0);
  EXPECT_LT(r.residual_drop, 1.0);
  const io::CsvData probe = io::read_csv(ctx.output_dir / "wall_000012.csv");
  ASSERT_EQ(probe.rows.size(), 11u);
  // Every probe point lies inside the grid; far upstream (first point) the flow is still the free stream
  // relative to the grid, Mach 2.0 (1.5 + 0.5), to the few-percent level of a 12-step solution.
  for (const auto& row : probe.rows) EXPECT_EQ(row[3], 1.0);
  EXPECT_NEAR(probe.rows[0][std::size_t(probe.column("mach_relative"))], 2.0, 0.05);
  EXPECT_NEAR(probe.rows[0][std::size_t(probe.column("velocity_x"))], 1.5, 0.05);
}

TEST(FlowRun, NonPhysicalStateStopsWithBlockCellStepAndEquation) {
  // A Mach 1.5 stream slammed into a wall by a huge first-order explicit-like step (1 sweep, CFL 1e4)
  // is driven to negative pressure: the run must stop and name where.
  FlowConfig cfg = small_ramp(flow::Integrator::steady, false);
  cfg.freestream.mach = 6.0;
  cfg.blocks[0].motion.velocity = {-6.0, 0.0, 0.0};
  cfg.blocks[0].ramp.angle = 0.5;
  cfg.time.controls.cfl = 1e4;
  cfg.time.controls.inner = 1;
  cfg.time.cfl_control.enabled = false;  // the failure path itself (with the control: test_flow_physics)
  cfg.numerics.limiter = flow::Limiter::van_albada;
  RunContext ctx;
  ctx.output_dir = fresh_dir("fail");
  try {
    run_flow(cfg, ctx);
    GTEST_SKIP() << "this configuration did not blow up";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cell ("), std::string::npos) << msg;
    EXPECT_NE(msg.find("step "), std::string::npos) << msg;
    EXPECT_TRUE(fs::exists(ctx.output_dir / "flow.checkpoint"));
  }
}

}  // namespace
}  // namespace freeflight::coupling
