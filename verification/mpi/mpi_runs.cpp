// Flow and trajectory runs under MPI (DESIGN.md "Parallelism"): run_mpi_comparison.cmake runs this on 1
// rank, then on 2, then on 1 again, and compares what the runs wrote byte for byte. The tests here check
// what each run must do by itself: finish, or fail on every rank with one and the same message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/free_flight.hpp"
#include "coupling/trajectory_run.hpp"
#include "parallel/collective_error.hpp"
#include "parallel/mpi_env.hpp"

namespace freeflight::coupling {
namespace {

namespace fs = std::filesystem;

fs::path out_root() {
  const char* env = std::getenv("FF_MPI_OUT");
  return env ? fs::path(env) : fs::temp_directory_path() / "ff_verify_mpi";
}

std::string tag(int ranks) { return "np" + std::to_string(ranks); }

// A fresh folder for this rank count, made by rank 0 while the others wait.
fs::path fresh_dir(const std::string& name) {
  const fs::path d = out_root() / (name + "_" + tag(parallel::size()));
  if (parallel::is_root()) {
    fs::remove_all(d);
    fs::create_directories(d);
  }
  parallel::barrier();
  return d;
}

// A run's message with its folder (which names the rank count) left out, to compare across rank counts.
void write_message(const fs::path& dir, std::string text) {
  const std::string d = dir.string();
  for (std::size_t at; (at = text.find(d)) != std::string::npos;) text.replace(at, d.size(), "<dir>");
  if (parallel::is_root()) std::ofstream(dir / "message.txt") << text << '\n';
}

using flow::BcKind;
using flow::Side;

// Three blocks of equal size, dealt round-robin (rank 0 owns blocks 1 and 3 on 2 ranks, so a rank-order
// sum of the residual would differ from the block-order one in the last bits): a translating 15 degree
// ramp in a Mach 1.5 stream and, downstream, a rotating and a fixed box whose floors are walls the
// stream (at 6 degrees incidence) runs into. BDF2 with two Newton sub-iterations.
FlowConfig three_blocks() {
  FlowConfig cfg;
  cfg.title = "two blocks";
  cfg.freestream.mach = 1.5;
  cfg.freestream.alpha = 0.1;
  FlowBlockConfig ramp;
  ramp.source = BlockSource::ramp;
  ramp.ramp.cells = {24, 10, 2};
  ramp.ramp.height = 1.5;
  ramp.ramp.span = 0.1;
  const IndexBox all{{0, 0, 0}, {24, 10, 2}};
  ramp.boundaries = {{BcKind::farfield, Side::imin, all},     {BcKind::extrapolation, Side::imax, all},
                     {BcKind::tangent_wall, Side::jmin, all}, {BcKind::farfield, Side::jmax, all},
                     {BcKind::symmetry, Side::kmin, all},     {BcKind::symmetry, Side::kmax, all}};
  ramp.motion.velocity = {-0.5, 0.0, 0.0};
  FlowBlockConfig box;
  box.source = BlockSource::box;
  box.box.lo = {2.5, 0.0, 0.0};
  box.box.hi = {3.5, 1.0, 0.1};
  box.box.cells = {24, 10, 2};
  box.box.name = "box";
  box.boundaries = {{BcKind::farfield, Side::imin, all},     {BcKind::farfield, Side::imax, all},
                    {BcKind::tangent_wall, Side::jmin, all}, {BcKind::farfield, Side::jmax, all},
                    {BcKind::symmetry, Side::kmin, all},     {BcKind::symmetry, Side::kmax, all}};
  box.motion.omega = {0.0, 0.0, 0.05};
  box.motion.point = {3.0, 0.5, 0.05};
  FlowBlockConfig still = box;  // a third, fixed box: on 2 ranks rank 0 owns blocks 1 and 3
  still.box.lo = {4.0, 0.0, 0.0};
  still.box.hi = {5.0, 1.0, 0.1};
  still.box.name = "still";
  still.motion = {};
  cfg.blocks = {ramp, box, still};
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.controls.dt = 0.05;
  cfg.time.controls.newton = 2;
  cfg.time.controls.inner = 3;
  cfg.time.steps = 12;
  cfg.output.every = 6;
  cfg.output.checkpoint_every = 4;
  // Through the ramp block, the gaps between the blocks (not found) and both boxes.
  cfg.output.probes.push_back({"line", {-0.4, 0.6, 0.05}, {4.9, 0.6, 0.05}, 27});
  return cfg;
}

TEST(MpiFlow, ThreeBlocksRunToTheEnd) {
  RunContext ctx;
  ctx.output_dir = fresh_dir("flow");
  const FlowResult r = run_flow(three_blocks(), ctx);
  EXPECT_EQ(r.steps, 12);
  ASSERT_EQ(r.distribution.blocks(), 3u);
  if (parallel::size() == 2) {
    EXPECT_EQ(r.distribution.owner, (std::vector<int>{0, 1, 0}));
  }
  // Both blocks carry a real residual (neither is a trivially uniform flow).
  EXPECT_GT(r.first_l2[0], 1e-6);
}

TEST(MpiFlow, FirstHalfForARestart) {
  FlowConfig cfg = three_blocks();
  cfg.time.steps = 5;
  RunContext ctx;
  ctx.output_dir = fresh_dir("half");
  EXPECT_EQ(run_flow(cfg, ctx).steps, 5);
}

// The rank count whose checkpoints this one continues: 1 -> 2, 2 -> 1, 3 -> 2.
int other_rank_count() { return parallel::size() == 2 ? 1 : 2; }

// Continues the other rank count's 5-step checkpoint to step 12: the result must be the straight run's.
TEST(MpiFlowRestart, ContinuesTheOtherRankCountsCheckpoint) {
  const int other = other_rank_count();
  const fs::path from = out_root() / ("half_" + tag(other)) / "flow.checkpoint";
  ASSERT_TRUE(fs::exists(from)) << from << ": run the other rank count first";
  RunContext ctx;
  ctx.output_dir = fresh_dir("restart");
  ctx.restart_from = from;
  EXPECT_EQ(run_flow(three_blocks(), ctx).steps, 12);
}

// A Mach 6 stream, a uniform block 1 and a steep ramp block 2 driven to a negative pressure by a huge
// step: every rank must stop with the message of block 2 (owned by rank 1 on 2 ranks).
// A box and a Mach 6 ramp stepped at CFL 1e4 with one sweep: the ramp's block (block 2) leaves physics.
FlowConfig two_blocks_at_cfl_1e4() {
  FlowConfig cfg;
  cfg.freestream.mach = 6.0;
  FlowBlockConfig box;
  box.source = BlockSource::box;
  box.box.cells = {24, 10, 2};
  box.box.hi = {1.0, 1.0, 0.1};
  const IndexBox all{{0, 0, 0}, {24, 10, 2}};
  for (Side s : {Side::imin, Side::imax, Side::jmin, Side::jmax})
    box.boundaries.push_back({BcKind::farfield, s, all});
  box.boundaries.push_back({BcKind::symmetry, Side::kmin, all});
  box.boundaries.push_back({BcKind::symmetry, Side::kmax, all});
  FlowBlockConfig ramp;
  ramp.source = BlockSource::ramp;
  ramp.ramp.cells = {24, 10, 2};
  ramp.ramp.height = 1.5;
  ramp.ramp.span = 0.1;
  ramp.ramp.angle = 0.5;
  ramp.boundaries = {{BcKind::farfield, Side::imin, all},     {BcKind::extrapolation, Side::imax, all},
                     {BcKind::tangent_wall, Side::jmin, all}, {BcKind::farfield, Side::jmax, all},
                     {BcKind::symmetry, Side::kmin, all},     {BcKind::symmetry, Side::kmax, all}};
  ramp.motion.velocity = {-6.0, 0.0, 0.0};
  cfg.blocks = {box, ramp};
  cfg.time.controls.cfl = 1e4;
  cfg.time.controls.inner = 1;
  cfg.time.steps = 12;
  return cfg;
}

TEST(MpiFlow, ABadCellInOneRanksBlockStopsEveryRankWithOneMessage) {
  FlowConfig cfg = two_blocks_at_cfl_1e4();
  cfg.time.cfl_control.enabled = false;  // the failure path itself
  RunContext ctx;
  ctx.output_dir = fresh_dir("fail");
  try {
    run_flow(cfg, ctx);
    FAIL() << "the run did not fail";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("block 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cell ("), std::string::npos) << msg;
    write_message(ctx.output_dir, msg);
  }
  EXPECT_TRUE(fs::exists(ctx.output_dir / "flow.checkpoint"));
}

// The same case with the automatic CFL control: every rank redoes the same steps at the same CFL (the
// failure flag and the norms are reduced over the ranks), so both rank counts write the same files.
TEST(MpiFlow, TheCflControlRedoesTheSameStepsOnEveryRank) {
  RunContext ctx;
  ctx.output_dir = fresh_dir("cfl_redo");
  const FlowResult r = run_flow(two_blocks_at_cfl_1e4(), ctx);
  EXPECT_EQ(r.steps, 12);
}

// Operator reuse (flow/operator_reuse.hpp) on both cases above: the blocks decide from their own data, and
// a step that failed on one rank rebuilds every rank's operators before its redo.
flow::OperatorReusePolicy reuse_policy(int every, double stall) {
  flow::OperatorReusePolicy p;
  p.rebuild_every = every;
  p.rebuild_on_stall = stall;
  return p;
}

TEST(MpiFlow, WithOperatorReuseTheCflControlRedoesTheSameStepsOnEveryRank) {
  FlowConfig cfg = two_blocks_at_cfl_1e4();
  cfg.time.controls.reuse = reuse_policy(5, 1.0);
  RunContext ctx;
  ctx.output_dir = fresh_dir("cfl_redo_reuse");
  EXPECT_EQ(run_flow(cfg, ctx).steps, 12);
}

TEST(MpiFlow, WithOperatorReuseThreeMovingBlocksRunToTheEnd) {
  FlowConfig cfg = three_blocks();
  cfg.time.controls.reuse = reuse_policy(3, 0.9);
  RunContext ctx;
  ctx.output_dir = fresh_dir("flow_reuse");
  EXPECT_EQ(run_flow(cfg, ctx).steps, 12);
}

TEST(MpiFlow, AFileOnlyRankZeroWritesFailsOnEveryRank) {
  RunContext ctx;
  ctx.output_dir = out_root() / "no_such_folder";  // residuals.csv cannot be made
  EXPECT_THROW(run_flow(three_blocks(), ctx), RunError);
}

// Many pieces that talk to each other (issue 13): a 40 x 16 x 2 ramp split into 8 pieces by
// max_piece_cells (the pieces depend on the grid and that number only, so every rank count runs the same
// pieces), steady; and the cylinder's four-block O-grid, BDF2. Halos cross ranks on 2 and 3 ranks.
FlowConfig split_ramp() {
  FlowConfig cfg;
  cfg.freestream.mach = 2.0;
  FlowBlockConfig ramp;
  ramp.source = BlockSource::ramp;
  ramp.ramp.cells = {40, 16, 2};
  const IndexBox all{{0, 0, 0}, ramp.ramp.cells};
  ramp.boundaries = {{BcKind::supersonic_inflow, Side::imin, all}, {BcKind::extrapolation, Side::imax, all},
                     {BcKind::tangent_wall, Side::jmin, all},      {BcKind::extrapolation, Side::jmax, all},
                     {BcKind::symmetry, Side::kmin, all},          {BcKind::symmetry, Side::kmax, all}};
  cfg.blocks = {ramp};
  cfg.connectivity.max_piece_cells = 160;
  cfg.time.controls.cfl = 20.0;
  cfg.time.controls.inner = 3;
  cfg.time.steps = 30;
  cfg.output.checkpoint_every = 15;
  cfg.output.probes.push_back({"line", {0.6, 0.1, 0.05}, {0.6, 0.99, 0.05}, 21});
  return cfg;
}

FlowConfig cylinder_bdf2() {
  FlowConfig cfg;
  cfg.freestream.mach = 0.3;
  cfg.freestream.alpha = 0.1;
  for (int b = 0; b < 4; ++b) {
    FlowBlockConfig bc;
    bc.source = BlockSource::cylinder_ogrid;
    bc.cylinder.cells = {32, 12, 1};
    bc.cylinder.blocks = 4;
    bc.cylinder.block = b;
    bc.cylinder.name = "cylinder" + std::to_string(b + 1);
    bc.cylinder.index = b;
    const IndexBox all{{0, 0, 0}, {8, 12, 1}};
    bc.boundaries = {{BcKind::tangent_wall, Side::jmin, all},
                     {BcKind::farfield, Side::jmax, all},
                     {BcKind::symmetry, Side::kmin, all},
                     {BcKind::symmetry, Side::kmax, all}};
    cfg.blocks.push_back(bc);
  }
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.controls.dt = 0.2;
  cfg.time.controls.newton = 2;
  cfg.time.controls.inner = 3;
  cfg.time.steps = 10;
  return cfg;
}

// Overset (issue 9): a one-block cylinder O-grid (seam joined automatically; wall inside, `overset` outside)
// moving at Mach 0.1 through a Cartesian background split into pieces, so that receivers and donors sit on
// different ranks and the assembly runs every step.
FlowConfig overset_cylinder() {
  FlowConfig cfg;
  cfg.freestream.mach = 0.3;
  cfg.freestream.alpha = 0.05;
  FlowBlockConfig bg;
  bg.source = BlockSource::box;
  bg.box.lo = {-4.0, -4.0, 0.0};
  bg.box.hi = {4.0, 4.0, 0.1};
  bg.box.cells = {32, 32, 1};
  bg.box.name = "background";
  const IndexBox bg_all{{0, 0, 0}, {32, 32, 1}};
  bg.boundaries = {{BcKind::farfield, Side::imin, bg_all}, {BcKind::farfield, Side::imax, bg_all},
                   {BcKind::farfield, Side::jmin, bg_all}, {BcKind::farfield, Side::jmax, bg_all},
                   {BcKind::symmetry, Side::kmin, bg_all}, {BcKind::symmetry, Side::kmax, bg_all}};
  FlowBlockConfig og;
  og.source = BlockSource::cylinder_ogrid;
  og.cylinder.radius = 0.5;
  og.cylinder.outer_radius = 1.5;
  og.cylinder.cells = {48, 12, 1};
  og.cylinder.blocks = 1;
  og.cylinder.name = "ogrid";
  og.cylinder.index = 1;
  const IndexBox og_all{{0, 0, 0}, {48, 12, 1}};
  og.boundaries = {{BcKind::tangent_wall, Side::jmin, og_all, 0},
                   {BcKind::overset, Side::jmax, og_all},
                   {BcKind::symmetry, Side::kmin, og_all},
                   {BcKind::symmetry, Side::kmax, og_all}};
  cfg.blocks = {bg, og};
  FlowBodyConfig body;
  body.name = "cylinder";
  body.blocks = {1};
  body.motion = motion::ConstantRateMotion{{0.1, 0.0, 0.0}, {}, {}};
  cfg.bodies = {body};
  cfg.overset.enabled = true;
  cfg.connectivity.max_piece_cells = 300;  // the background in 4 pieces, the O-grid in 2
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.controls.dt = 0.2;
  cfg.time.controls.newton = 2;
  cfg.time.controls.inner = 3;
  cfg.time.steps = 8;
  cfg.output.every = 4;
  cfg.output.checkpoint_every = 4;
  return cfg;
}

TEST(MpiFlow, OversetCylinderRunsToTheEnd) {
  RunContext ctx;
  ctx.output_dir = fresh_dir("overset");
  const FlowResult r = run_flow(overset_cylinder(), ctx);
  EXPECT_EQ(r.steps, 8);
  EXPECT_GE(r.distribution.blocks(), 4u);
}

// The overset cylinder as a free flight: the O-grid a store of 5 kg that the flow's loads and gravity
// move (pinned: frame C follows its CG, the background takes V_C), its loads reduced over the ranks and
// its motion integrated alike on every rank. Histories, fields and checkpoints equal across rank counts.
TEST(MpiFreeFlight, OversetCylinderFliesToTheEnd) {
  FreeFlightConfig c;
  c.flow = overset_cylinder();
  c.flow.bodies[0].motion = motion::FixedPose{};
  c.flow.frame.follow_body = 0;
  c.flow.scales.dimensional = true;
  c.flow.scales.length = 1.0;
  c.flow.scales.density = 1.2;
  c.flow.scales.speed_of_sound = 340.0;
  c.flow.scales.temperature = 288.0;
  FreeFlightStore s;
  s.flow_body = 0;
  s.motion.body.name = "cylinder";
  s.motion.body.main.mass = 5.0;
  s.motion.body.main.inertia = motion::inertia_tensor(0.6, 0.6, 0.6, 0.0, 0.0, 0.0);
  c.stores = {s};
  c.mode = FreeFlightMode::pinned;
  c.atmosphere.release_altitude = 1000.0;
  const Vec5 w = freestream_state(c.flow.freestream);
  c.air_velocity = Vec3{w[1], w[2], w[3]} * c.flow.scales.speed_of_sound;
  c.end_time = 100.0;  // the [time] steps end it
  RunContext ctx;
  ctx.output_dir = fresh_dir("free_flight");
  const FreeFlightResult r = run_free_flight(c, ctx);
  EXPECT_EQ(r.flow.steps, 8);
}

TEST(MpiFlow, SplitRampRunsToTheEnd) {
  RunContext ctx;
  ctx.output_dir = fresh_dir("split");
  const FlowResult r = run_flow(split_ramp(), ctx);
  EXPECT_EQ(r.steps, 30);
  EXPECT_EQ(r.distribution.blocks(), 8u);
}

TEST(MpiFlow, SplitRampFirstHalfForARestart) {
  FlowConfig cfg = split_ramp();
  cfg.time.steps = 10;  // the restart then writes the checkpoints of steps 15 and 30, as the straight run
  RunContext ctx;
  ctx.output_dir = fresh_dir("split_half");
  EXPECT_EQ(run_flow(cfg, ctx).steps, 10);
}

TEST(MpiFlow, CylinderOGridRunsToTheEnd) {
  RunContext ctx;
  ctx.output_dir = fresh_dir("cylinder");
  EXPECT_EQ(run_flow(cylinder_bdf2(), ctx).steps, 10);
}

TEST(MpiFlowRestart, SplitRampContinuesTheOtherRankCountsCheckpoint) {
  const fs::path from = out_root() / ("split_half_" + tag(other_rank_count())) / "flow.checkpoint";
  ASSERT_TRUE(fs::exists(from)) << from << ": run the other rank count first";
  RunContext ctx;
  ctx.output_dir = fresh_dir("split_restart");
  ctx.restart_from = from;
  EXPECT_EQ(run_flow(split_ramp(), ctx).steps, 30);
}

// A store on aerodynamic tables, released with an ejector: every rank integrates it, rank 0 writes.
TrajectoryConfig store_drop() {
  TrajectoryConfig c;
  TrajectoryBody b;
  b.body.name = "store";
  b.body.main = {500.0, motion::inertia_tensor(20.0, 300.0, 310.0, 0.0, 0.0, 0.0)};
  b.body.cg = {1.2, 0.0, 0.0};
  b.release_time = 0.02;
  b.loads = LoadSource::aero_table;
  motion::AeroTable& t = b.aero_table;
  t.mach = {0.3, 1.2};
  t.alpha_total = {0.0, 0.6};
  for (double m : t.mach)
    for (double a : t.alpha_total)
      t.coefficients.push_back({0.25 + 0.05 * m, 3.0 * a, 0.0, 0.0, -1.5 * a, 0.0});
  t.damping_mach = {0.3, 1.2};
  t.damping = {{-4.0, -40.0, -40.0}, {-3.0, -30.0, -30.0}};
  b.aero_reference = {0.15, 0.4, {1.1, 0.0, 0.0}};
  motion::Ejector e;
  e.name = "piston";
  e.point = {1.0, 0.15, 0.0};
  e.direction = {0.0, -1.0, 0.0};
  e.table = motion::EjectorTable::force_vs_time;
  e.abscissa = {0.0, 0.05};
  e.force = {30000.0, 30000.0};
  e.end_time = 0.05;
  b.ejectors = {e};
  c.bodies = {b};
  c.atmosphere = {motion::AtmosphereModel::us1976, 3000.0};
  c.air_velocity = free_stream_velocity(250.0, 0.03, 0.0);
  c.dt = 1e-3;
  c.end_time = 0.4;
  c.checkpoint_every = 100;
  return c;
}

TEST(MpiTrajectory, StoreDropRunsToTheEnd) {
  RunContext ctx;
  ctx.output_dir = fresh_dir("trajectory");
  const TrajectoryResult r = run_trajectory(store_drop(), ctx);
  EXPECT_EQ(r.steps, 400);
  // Only rank 0 wrote, and it wrote every row (header, t = 0 and 400 steps).
  if (parallel::is_root()) {
    std::ifstream f(telemetry_file(ctx.output_dir, "store"));
    long lines = 0;
    for (std::string l; std::getline(f, l);) ++lines;
    EXPECT_EQ(lines, 402);
  }
}

TEST(MpiTrajectory, NonFiniteMotionStopsEveryRankWithOneMessage) {
  TrajectoryConfig c = store_drop();
  c.bodies[0].ejectors[0].force = {1e306, 1e306};  // overflows the rates within a step
  c.bodies[0].loads = LoadSource::none;            // in vacuum: no atmosphere to leave first
  c.atmosphere.model = motion::AtmosphereModel::constant;
  RunContext ctx;
  ctx.output_dir = fresh_dir("trajectory_fail");
  try {
    run_trajectory(c, ctx);
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("no longer finite"), std::string::npos) << e.what();
    write_message(ctx.output_dir, e.what());
  }
  EXPECT_TRUE(fs::exists(trajectory_checkpoint_file(ctx.output_dir)));
}

TEST(MpiTrajectory, AFileOnlyRankZeroWritesFailsOnEveryRank) {
  RunContext ctx;
  ctx.output_dir = out_root() / "no_such_folder";  // the telemetry file cannot be made
  EXPECT_THROW(run_trajectory(store_drop(), ctx), RunError);
}

}  // namespace
}  // namespace freeflight::coupling
