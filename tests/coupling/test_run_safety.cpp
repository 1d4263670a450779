// Run robustness (issue 7 sections 3-5): stop requests, restarts that refuse another deck or a finished
// run, histories cut back exactly, write failures that name their cause and keep the good checkpoint.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "core/stop_request.hpp"
#include "coupling/flow_checkpoint.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/trajectory_checkpoint.hpp"
#include "coupling/trajectory_run.hpp"
#include "io/csv_table.hpp"
#include "test_files.hpp"

namespace freeflight::coupling {
namespace {

using test::count_lines;
using test::slurp;

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) { return test::scratch_dir("ff_test_safety_", name); }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// A 12 x 5 x 2 box in uniform Mach 0.5 flow with a wall below: a few cheap unsteady steps.
FlowConfig small_flow(long steps) {
  FlowConfig cfg;
  cfg.freestream.mach = 0.5;
  cfg.freestream.alpha = 0.05;
  FlowBlockConfig b;
  b.source = BlockSource::box;
  b.box.cells = {12, 5, 2};
  const IndexBox all{{0, 0, 0}, b.box.cells};
  using flow::BcKind;
  using flow::Side;
  b.boundaries = {{BcKind::farfield, Side::imin, all},     {BcKind::farfield, Side::imax, all},
                  {BcKind::tangent_wall, Side::jmin, all}, {BcKind::farfield, Side::jmax, all},
                  {BcKind::symmetry, Side::kmin, all},     {BcKind::symmetry, Side::kmax, all}};
  b.motion.velocity = {-0.3, 0.0, 0.0};
  cfg.blocks.push_back(b);
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.controls.dt = 0.05;
  cfg.time.controls.newton = 2;
  cfg.time.controls.inner = 3;
  cfg.time.steps = steps;
  cfg.output.vtk = false;
  return cfg;
}

TrajectoryConfig drop(double end_time) {
  TrajectoryConfig c;
  TrajectoryBody b;
  b.body.name = "store";
  b.body.main = {900.0, motion::inertia_tensor(30.0, 400.0, 410.0, 0.0, 0.0, 0.0)};
  b.body.cg = {1.5, 0.0, 0.0};
  b.velocity = {0.0, -2.0, 0.0};
  b.omega = {1.0, 0.0, 0.2};
  c.bodies.push_back(b);
  c.atmosphere = {motion::AtmosphereModel::constant, 3000.0};
  c.dt = 0.01;
  c.end_time = end_time;
  return c;
}

// --- stop requests (SIGINT / SIGTERM) ---

TEST(RunSafety, FlowStopRequestFinishesTheStepCheckpointsAndRestartsBitForBit) {
  const FlowConfig cfg = small_flow(8);
  RunContext whole;
  whole.output_dir = fresh_dir("flow_whole");
  const FlowResult rw = run_flow(cfg, whole);

  RunContext a;
  a.output_dir = fresh_dir("flow_stopped");
  a.progress = [](const ProgressInfo& p) {
    if (p.step == 3) request_stop(SIGTERM);  // as the handler does, during step 3's reporting
  };
  const FlowResult ra = run_flow(cfg, a);
  clear_stop_request();
  EXPECT_EQ(ra.interrupted_by, SIGTERM);
  EXPECT_EQ(ra.steps, 4);  // the request is read after the next step
  EXPECT_NE(ra.stop_reason.find("interrupted by SIGTERM after step 4"), std::string::npos) << ra.stop_reason;
  EXPECT_EQ(read_flow_checkpoint(a.output_dir / "flow.checkpoint").run.state.steps_done, 4);
  EXPECT_EQ(count_lines(a.output_dir / "residuals.csv"), 1 + 4);  // flushed, every row whole

  RunContext b;
  b.output_dir = a.output_dir;
  b.restart_from = a.output_dir / "flow.checkpoint";
  const FlowResult rb = run_flow(cfg, b);
  EXPECT_EQ(rb.interrupted_by, 0);
  ASSERT_EQ(rw.steps, rb.steps);
  EXPECT_EQ(rw.blocks[0].q.storage(), rb.blocks[0].q.storage());
  EXPECT_EQ(slurp(whole.output_dir / "residuals.csv"), slurp(b.output_dir / "residuals.csv"));
  EXPECT_EQ(slurp(whole.output_dir / "flow_000008.q"), slurp(b.output_dir / "flow_000008.q"));
}

TEST(RunSafety, TrajectoryStopRequestFinishesTheStepCheckpointsAndRestartsBitForBit) {
  RunContext whole;
  whole.output_dir = fresh_dir("traj_whole");
  run_trajectory(drop(0.5), whole);

  RunContext a;
  a.output_dir = fresh_dir("traj_stopped");
  a.progress = [](const ProgressInfo& p) {
    if (p.step == 17) request_stop(SIGINT);
  };
  const TrajectoryResult ra = run_trajectory(drop(0.5), a);
  clear_stop_request();
  EXPECT_EQ(ra.interrupted_by, SIGINT);
  EXPECT_EQ(ra.steps, 18);  // the request came after step 17's checkpoint decision: one more step
  EXPECT_EQ(read_trajectory_checkpoint(trajectory_checkpoint_file(a.output_dir)).step, 18);
  EXPECT_EQ(count_lines(telemetry_file(a.output_dir, "store")), 1 + 1 + 18);

  RunContext b;
  b.output_dir = a.output_dir;
  b.restart_from = trajectory_checkpoint_file(a.output_dir);
  run_trajectory(drop(0.5), b);
  EXPECT_EQ(slurp(telemetry_file(whole.output_dir, "store")), slurp(telemetry_file(b.output_dir, "store")));
  EXPECT_EQ(slurp(trajectory_checkpoint_file(whole.output_dir)),
            slurp(trajectory_checkpoint_file(b.output_dir)));
}

// A periodic checkpoint by wall time: with a tiny interval every step is checkpointed.
TEST(RunSafety, WallTimeCheckpointsDuringTheRun) {
  TrajectoryConfig c = drop(0.3);
  c.checkpoint_minutes = 1e-12;
  RunContext ctx;
  ctx.output_dir = fresh_dir("traj_wall");
  long seen = -1;
  ctx.progress = [&](const ProgressInfo& p) {
    if (p.step == 5) seen = read_trajectory_checkpoint(trajectory_checkpoint_file(ctx.output_dir)).step;
  };
  run_trajectory(c, ctx);
  EXPECT_EQ(seen, 5);
  EXPECT_TRUE(fs::exists(ctx.output_dir / "checkpoint.bin.prev"));

  FlowConfig f = small_flow(4);
  f.output.checkpoint_minutes = 1e-12;
  RunContext fc;
  fc.output_dir = fresh_dir("flow_wall");
  long flow_seen = -1;
  fc.progress = [&](const ProgressInfo& p) {
    if (p.step == 3) flow_seen = read_flow_checkpoint(fc.output_dir / "flow.checkpoint").run.state.steps_done;
  };
  run_flow(f, fc);
  EXPECT_EQ(flow_seen, 2);  // flow reports a step before checkpointing it
}

// --- restarts: another deck refused naming what differs; safe changes allowed; finished runs ---

TEST(RunSafety, FlowRestartFromAnotherDeckOnTheSameGridIsRefusedNamingWhatDiffers) {
  RunContext a;
  a.output_dir = fresh_dir("flow_deck_a");
  run_flow(small_flow(3), a);
  FlowConfig other = small_flow(6);
  other.freestream.mach = 0.6;
  RunContext b;
  b.output_dir = fresh_dir("flow_deck_b");
  b.restart_from = a.output_dir / "flow.checkpoint";
  const std::string m = message_of([&] { run_flow(other, b); });
  EXPECT_NE(m.find("another deck"), std::string::npos) << m;
  EXPECT_NE(m.find("freestream.mach: 0.5 in the checkpoint, 0.6 in the deck"), std::string::npos) << m;
  EXPECT_THROW(check_flow_restart(other, b.restart_from), InputError);
  // Safe changes: more steps, other output; listed, not refused.
  FlowConfig more = small_flow(6);
  more.output.plot3d = false;
  const RestartCheck rc = check_flow_restart(more, b.restart_from);
  EXPECT_FALSE(rc.finished);
  ASSERT_EQ(rc.allowed_changes.size(), 2u);
  EXPECT_NE(rc.allowed_changes[0].find("output.plot3d"), std::string::npos) << rc.allowed_changes[0];
  EXPECT_NE(rc.allowed_changes[1].find("time.steps: 3 in the checkpoint, 6 in the deck"), std::string::npos);
  // A changed dt from step 1 on changes steps already done: refused; a schedule after step 3 is not.
  FlowConfig later = small_flow(6);
  later.time.schedule.push_back({5, 0.02, {}, {}, {}, {}, {}, {}});
  EXPECT_NO_THROW(check_flow_restart(later, b.restart_from));
  FlowConfig earlier = small_flow(6);
  earlier.time.schedule.push_back({2, 0.02, {}, {}, {}, {}, {}, {}});
  EXPECT_THROW(check_flow_restart(earlier, b.restart_from), InputError);
  // The update limit, a step control: on from step 1 it would have changed steps done (refused, named); on
  // from a schedule entry after the checkpoint's step it is a safety net for the steps to come (allowed).
  FlowConfig limited = small_flow(6);
  limited.time.controls.update_limit = 0.5;
  const std::string lm = message_of([&] { check_flow_restart(limited, b.restart_from); });
  EXPECT_NE(lm.find("numerics.update_limit"), std::string::npos) << lm;
  FlowConfig limited_later = small_flow(6);
  flow::ScheduleEntry on;
  on.at_step = 4;
  on.update_limit = 0.5;
  limited_later.time.schedule.push_back(on);
  const RestartCheck lc = check_flow_restart(limited_later, b.restart_from);
  bool listed = false;
  for (const std::string& ch : lc.allowed_changes)
    listed = listed || ch.find("update_limit") != std::string::npos;
  EXPECT_TRUE(listed);
  // The switches that are on by default: turned off, a physics change the checkpoint's run did not make.
  FlowConfig three_d = small_flow(6);
  three_d.numerics.two_dimensional = false;
  EXPECT_NE(message_of([&] { check_flow_restart(three_d, b.restart_from); }).find("numerics.two_dimensional"),
            std::string::npos);
  FlowConfig plain_roe = small_flow(6);
  plain_roe.numerics.flux.positivity_fallback = false;
  EXPECT_NE(
      message_of([&] { check_flow_restart(plain_roe, b.restart_from); }).find("numerics.positivity_fallback"),
      std::string::npos);
  RunContext c;
  c.output_dir = fresh_dir("flow_deck_c");
  c.restart_from = b.restart_from;
  EXPECT_NO_THROW(run_flow(limited_later, c));
}

TEST(RunSafety, TrajectoryRestartWithAnotherMassIsRefusedNamingIt) {
  RunContext a;
  a.output_dir = fresh_dir("traj_mass_a");
  TrajectoryConfig c = drop(0.2);
  c.checkpoint_every = 5;
  run_trajectory(c, a);
  TrajectoryConfig lighter = drop(0.4);
  lighter.bodies[0].body.main.mass = 400.0;
  const std::string m =
      message_of([&] { check_trajectory_restart(lighter, trajectory_checkpoint_file(a.output_dir)); });
  EXPECT_NE(m.find("body \"store\".mass (kg): 900 in the checkpoint, 400 in the deck"), std::string::npos)
      << m;
}

TEST(RunSafety, RestartOfAFinishedRunDoesNothing) {
  TrajectoryConfig ground = drop(100.0);
  ground.atmosphere.release_altitude = 2.0;
  RunContext a;
  a.output_dir = fresh_dir("traj_finished");
  const TrajectoryResult ra = run_trajectory(ground, a);
  ASSERT_EQ(ra.stop_reason, "ground");
  const std::string telemetry = slurp(telemetry_file(a.output_dir, "store"));
  const std::string checkpoint = slurp(trajectory_checkpoint_file(a.output_dir));
  RunContext b;
  b.output_dir = a.output_dir;
  b.restart_from = trajectory_checkpoint_file(a.output_dir);
  EXPECT_TRUE(check_trajectory_restart(ground, b.restart_from).finished);
  const TrajectoryResult rb = run_trajectory(ground, b);
  EXPECT_TRUE(rb.already_finished);
  EXPECT_EQ(rb.steps, ra.steps);  // no step below ground
  EXPECT_EQ(slurp(telemetry_file(a.output_dir, "store")), telemetry);
  EXPECT_EQ(slurp(trajectory_checkpoint_file(a.output_dir)), checkpoint);

  RunContext f;
  f.output_dir = fresh_dir("flow_finished");
  run_flow(small_flow(3), f);
  RunContext g;
  g.output_dir = f.output_dir;
  g.restart_from = f.output_dir / "flow.checkpoint";
  const FlowResult rg = run_flow(small_flow(3), g);
  EXPECT_TRUE(rg.already_finished);
  EXPECT_EQ(rg.steps, 3);
}

// A kill in mid-row leaves a torn telemetry row after the checkpoint; the restart cuts back to the
// checkpoint's step exactly and the file ends as the uninterrupted run's.
TEST(RunSafety, TrajectoryRestartCutsTornAndLaterTelemetryRowsExactly) {
  RunContext whole;
  whole.output_dir = fresh_dir("traj_cut_whole");
  run_trajectory(drop(0.3), whole);
  RunContext a;
  a.output_dir = fresh_dir("traj_cut");
  TrajectoryConfig first = drop(0.3);
  first.checkpoint_every = 10;
  a.progress = [](const ProgressInfo& p) {
    if (p.step == 14) request_stop(SIGKILL);  // any signal: stops after step 14 with a checkpoint
  };
  run_trajectory(first, a);
  clear_stop_request();
  {
    // Rows a killed run wrote after its checkpoint, the last one torn.
    std::ofstream t(telemetry_file(a.output_dir, "store"), std::ios::app);
    t << "0.15,1,2,3\n0.16,1.5,2";
  }
  RunContext b;
  b.output_dir = a.output_dir;
  b.restart_from = trajectory_checkpoint_file(a.output_dir);
  run_trajectory(drop(0.3), b);
  EXPECT_EQ(slurp(telemetry_file(whole.output_dir, "store")), slurp(telemetry_file(b.output_dir, "store")));
}

// A run that ended between telemetry rows wrote a last row off the telemetry grid; continued to a later
// end time, the file is still the uninterrupted run's.
TEST(RunSafety, ContinuingAFinishedRunBetweenTelemetryRowsKeepsTheFileExact) {
  TrajectoryConfig c = drop(0.3);
  c.telemetry_every = 4;
  RunContext whole;
  whole.output_dir = fresh_dir("traj_grid_whole");
  run_trajectory(c, whole);
  TrajectoryConfig first = c;
  first.end_time = 0.13;  // 13 steps: the last row is off the 4-step grid
  RunContext a;
  a.output_dir = fresh_dir("traj_grid");
  run_trajectory(first, a);
  RunContext b;
  b.output_dir = a.output_dir;
  b.restart_from = trajectory_checkpoint_file(a.output_dir);
  run_trajectory(c, b);
  EXPECT_EQ(slurp(telemetry_file(whole.output_dir, "store")), slurp(telemetry_file(b.output_dir, "store")));
}

// --- damaged checkpoints ---

TEST(RunSafety, FlowCheckpointWithAFlippedBitIsRefusedAndThePreviousOneUsed) {
  RunContext a;
  a.output_dir = fresh_dir("flow_flip");
  FlowConfig cfg = small_flow(4);
  cfg.output.checkpoint_every = 2;
  run_flow(cfg, a);
  const fs::path file = a.output_dir / "flow.checkpoint";
  ASSERT_TRUE(fs::exists(previous_of(file)));
  std::string bytes = slurp(file);
  for (std::size_t at : {std::size_t(9), bytes.size() / 3, bytes.size() / 2, bytes.size() - 3}) {
    std::string bad = bytes;
    bad[at] = char(bad[at] ^ 0x10);
    { std::ofstream(file, std::ios::binary | std::ios::trunc) << bad; }
    // The damaged file is not used; its .prev (step 2) is.
    EXPECT_EQ(read_flow_checkpoint(file).run.state.steps_done, 2) << at;
    const fs::path lone = a.output_dir / "lone.checkpoint";
    { std::ofstream(lone, std::ios::binary | std::ios::trunc) << bad; }
    const std::string m = message_of([&] { read_flow_checkpoint(lone); });
    EXPECT_NE(m.find("damaged"), std::string::npos) << at << ": " << m;
  }
}

TEST(RunSafety, CheckpointOfTheOtherKindIsRefusedAndCountersAreRangeChecked) {
  RunContext t;
  t.output_dir = fresh_dir("kind_traj");
  run_trajectory(drop(0.05), t);
  const std::string m = message_of([&] { read_flow_checkpoint(trajectory_checkpoint_file(t.output_dir)); });
  EXPECT_NE(m.find("is a trajectory checkpoint, this case is a flow case"), std::string::npos) << m;
  EXPECT_THROW(check_flow_restart(small_flow(3), trajectory_checkpoint_file(t.output_dir)), InputError);

  // A sound envelope (good checksum) around a step counter of -9.2e18 is still refused.
  ByteWriter w;
  CheckpointMeta meta;
  meta.step = std::numeric_limits<std::int64_t>::min();
  write_meta(w, meta);
  const fs::path file = t.output_dir / "negative.checkpoint";
  write_checkpoint_file(file, CheckpointKind::flow, flow_checkpoint_version, w.buffer());
  const std::string n = message_of([&] { read_flow_checkpoint(file); });
  EXPECT_NE(n.find("step counter -9223372036854775808 is out of range"), std::string::npos) << n;
}

// A checkpoint of the format before checksums is refused with a plain reason, not parsed.
TEST(RunSafety, CheckpointOfTheOldFormatIsRefusedPlainly) {
  const fs::path dir = fresh_dir("old_format");
  {
    std::ofstream(dir / "flow.checkpoint", std::ios::binary)
        << std::string("FFFLOW01") + std::string(64, '\x7f');
  }
  const std::string m = message_of([&] { read_flow_checkpoint(dir / "flow.checkpoint"); });
  EXPECT_NE(m.find("older freeflight"), std::string::npos) << m;
  { std::ofstream(dir / "empty.bin", std::ios::binary); }
  EXPECT_NE(
      message_of([&] { read_trajectory_checkpoint(dir / "empty.bin"); }).find("not a freeflight checkpoint"),
      std::string::npos);
}

// --- full disk: every write checked, the good checkpoint kept and named ---

TEST(RunSafety, FullDiskDuringACheckpointKeepsTheGoodOneAndNamesTheReason) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TrajectoryConfig c = drop(0.5);
  c.checkpoint_every = 10;
  RunContext ctx;
  ctx.output_dir = fresh_dir("traj_full");
  // After the checkpoint of step 10 the disk "fills": the next checkpoint's temporary is /dev/full.
  ctx.progress = [&](const ProgressInfo& p) {
    if (p.step == 12)
      fs::create_symlink("/dev/full", temporary_of(trajectory_checkpoint_file(ctx.output_dir)));
  };
  const std::string m = message_of([&] { run_trajectory(c, ctx); });
  EXPECT_NE(m.find("No space left on device"), std::string::npos) << m;
  EXPECT_NE(m.find("the checkpoint of step 10 in"), std::string::npos) << m;
  EXPECT_NE(m.find("is still good"), std::string::npos) << m;
  EXPECT_EQ(read_trajectory_checkpoint(trajectory_checkpoint_file(ctx.output_dir)).step, 10);
}

TEST(RunSafety, FullDiskForAHistoryStopsTheRunWithTheReason) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  RunContext ctx;
  ctx.output_dir = fresh_dir("flow_full");
  fs::create_symlink("/dev/full", ctx.output_dir / "residuals.csv");
  const std::string m = message_of([&] { run_flow(small_flow(3), ctx); });
  EXPECT_NE(m.find("residuals.csv: cannot write: No space left on device"), std::string::npos) << m;
  EXPECT_NE(m.find("no checkpoint had been written yet"), std::string::npos) << m;

  io::CsvTable t("/dev/full", {"a", "b"});
  t.row({1.0, 2.0});
  EXPECT_THROW(t.flush(), WriteError);
}

// Field output too: Plot3D q, the VTK multiblock file and a probe, each on a full disk.
TEST(RunSafety, FullDiskForFieldOutputNamesTheFileTheReasonAndTheGoodCheckpoint) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const char* name : {"flow_000003.q", "flow_000003.vtm", "line_000003.csv", "flow_cells.xyz"}) {
    FlowConfig cfg = small_flow(3);
    cfg.output.vtk = true;
    cfg.output.checkpoint_every = 2;
    cfg.output.probes.push_back({"line", {0.1, 0.5, 0.5}, {0.9, 0.5, 0.5}, 3});
    RunContext ctx;
    ctx.output_dir = fresh_dir("flow_full_output");
    fs::create_symlink("/dev/full", ctx.output_dir / name);
    const std::string m = message_of([&] { run_flow(cfg, ctx); });
    EXPECT_NE(m.find(std::string(name) + ": cannot write: No space left on device"), std::string::npos) << m;
    EXPECT_NE(m.find("the checkpoint of step 2 in"), std::string::npos) << m;
    EXPECT_EQ(read_flow_checkpoint(ctx.output_dir / "flow.checkpoint").run.state.steps_done, 2);
  }
}

// --- run failures keep and name the checkpoint; every stop is said ---

TEST(RunSafety, LeavingTheAtmosphereModelKeepsAndNamesTheCheckpoint) {
  TrajectoryConfig c = drop(10.0);
  c.atmosphere = {motion::AtmosphereModel::us1976, 85990.0};
  c.bodies[0].velocity = {0.0, 100.0, 0.0};  // climbs out of the table's 86 km
  c.stop_at_ground = false;
  RunContext ctx;
  ctx.output_dir = fresh_dir("traj_space");
  const std::string m = message_of([&] { run_trajectory(c, ctx); });
  EXPECT_NE(m.find("outside the atmosphere model"), std::string::npos) << m;
  EXPECT_NE(m.find("is kept in"), std::string::npos) << m;
  const TrajectoryCheckpoint ck = read_trajectory_checkpoint(trajectory_checkpoint_file(ctx.output_dir));
  EXPECT_GT(ck.step, 5);
  EXPECT_LT(ck.step, 20);
}

TEST(RunSafety, EveryStopIsSaid) {
  TrajectoryConfig ground = drop(100.0);
  ground.atmosphere.release_altitude = 2.0;
  RunContext a;
  a.output_dir = fresh_dir("say_ground");
  const TrajectoryResult r = run_trajectory(ground, a);
  EXPECT_NE(r.stop_note.find("stopped at the ground"), std::string::npos) << r.stop_note;
  EXPECT_GT(r.impact_time, 0.0);
  EXPECT_LE(r.impact_time, r.time);
  EXPECT_GT(r.impact_time, r.time - ground.dt);
  EXPECT_GT(r.impact_speed, 2.0);

  TrajectoryConfig zero = drop(100.0);
  zero.atmosphere.release_altitude = 0.0;
  RunContext z;
  z.output_dir = fresh_dir("say_zero");
  const TrajectoryResult rz = run_trajectory(zero, z);
  EXPECT_EQ(rz.steps, 1);
  EXPECT_NE(rz.stop_note.find("the release altitude is 0 m"), std::string::npos) << rz.stop_note;

  RunContext e;
  e.output_dir = fresh_dir("say_end");
  EXPECT_NE(run_trajectory(drop(0.05), e).stop_note.find("stopped at the end time"), std::string::npos);

  FlowConfig target = small_flow(3);
  target.time.residual_orders = 8.0;
  RunContext f;
  f.output_dir = fresh_dir("say_missed");
  const FlowResult rf = run_flow(target, f);
  EXPECT_TRUE(rf.target_missed);
  EXPECT_NE(rf.stop_reason.find("residual target missed"), std::string::npos) << rf.stop_reason;
}

}  // namespace
}  // namespace freeflight::coupling
