#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "coupling/trajectory_checkpoint.hpp"
#include "coupling/trajectory_run.hpp"
#include "test_files.hpp"

using namespace freeflight;
using namespace freeflight::coupling;
namespace fs = std::filesystem;

namespace {

using test::count_lines;
using test::slurp;

fs::path fresh_dir(const std::string& name) { return test::scratch_dir("ff_test_trajectory_", name); }

TrajectoryBody plain_body() {
  TrajectoryBody b;
  b.body.name = "store";
  b.body.main = {900.0, motion::inertia_tensor(30.0, 400.0, 410.0, 0.0, 0.0, 0.0)};
  b.body.cg = {1.5, 0.0, 0.0};
  return b;
}

TrajectoryConfig vacuum(double end_time) {
  TrajectoryConfig c;
  c.bodies.push_back(plain_body());
  c.atmosphere = {motion::AtmosphereModel::constant, 3000.0};
  c.dt = 0.01;
  c.end_time = end_time;
  return c;
}

// A small table with restoring pitch and damping, for runs on aerodynamics.
motion::AeroTable small_table() {
  motion::AeroTable t;
  t.mach = {0.2, 1.0};
  t.alpha_total = {0.0, 0.5, 1.0};
  for (double m : t.mach)
    for (double a : t.alpha_total)
      t.coefficients.push_back({0.3 + 0.1 * m, 4.0 * a, 0.0, 0.01, -2.0 * a, 0.0});
  t.damping_mach = {0.2, 1.0};
  t.damping = {{-5.0, -60.0, -60.0}, {-4.0, -50.0, -50.0}};
  return t;
}

// A store with two prescribed fins (one with an additional cycle), a free fin, two ejectors (stroke and
// time tables), released at 0.05 s, on tables: every piece of state a checkpoint must carry.
TrajectoryConfig everything(double end_time) {
  TrajectoryConfig c = vacuum(end_time);
  c.dt = 1e-3;
  c.air_velocity = free_stream_velocity(200.0, 0.05, 0.01);
  TrajectoryBody& b = c.bodies.front();
  b.release_time = 0.05;
  b.loads = LoadSource::aero_table;
  b.aero_table = small_table();
  b.aero_reference = {0.2, 0.5, {1.4, 0.0, 0.0}};
  b.velocity = {0.0, -1.0, 0.0};
  b.omega = {2.0, 0.0, 0.1};
  for (int i = 0; i < 3; ++i) {
    motion::HingedComponent f;
    f.name = "fin" + std::to_string(i + 1);
    f.mass = {3.0, motion::inertia_tensor(0.05, 0.02, 0.07, 0.0, 0.0, 0.0)};
    f.cg = {3.0, 0.2 * (i + 1), 0.0};
    f.hinge_point = {2.9, 0.1, 0.0};
    f.hinge_axis = normalized(Vec3{0.0, 0.5, i == 1 ? -0.5 : 0.5});
    if (i < 2) {
      f.cycles = {{0.06, 0.1, 0.12, 0.15, 2.0}};
      if (i == 0) f.cycles.push_back({0.2, 0.22, 0.25, 0.3, -1.0});
    } else {
      f.mode = motion::HingeMode::free;
      f.free.spring_stiffness = 20.0;
      f.free.damping = 0.2;
    }
    b.body.components.push_back(f);
  }
  motion::Ejector fwd;
  fwd.name = "forward";
  fwd.point = {1.0, 0.2, 0.0};
  fwd.table = motion::EjectorTable::force_vs_stroke;
  fwd.abscissa = {0.0, 0.1};
  fwd.force = {40000.0, 30000.0};
  fwd.stroke_length = 0.1;
  motion::Ejector aft = fwd;
  aft.name = "aft";
  aft.point = {2.0, 0.2, 0.0};
  aft.table = motion::EjectorTable::force_vs_time;
  aft.abscissa = {0.0, 0.0537};
  aft.force = {50000.0, 50000.0};
  aft.end_time = 0.0537;
  b.ejectors = {fwd, aft};
  c.checkpoint_every = 100;
  return c;
}

}  // namespace

// In vacuum with constant gravity the run follows the parabola (RK4 integrates it exactly; the release
// state is at rest), writes one telemetry row per step plus the initial one, and stops at the end time.
TEST(TrajectoryRun, VacuumDropFollowsTheParabolaAndWritesTelemetry) {
  const fs::path dir = fresh_dir("vacuum");
  RunContext ctx;
  ctx.output_dir = dir;
  long progress_calls = 0;
  ctx.progress = [&](const ProgressInfo&) { ++progress_calls; };
  const TrajectoryResult r = run_trajectory(vacuum(2.0), ctx);
  EXPECT_EQ(r.stop_reason, "end time");
  EXPECT_EQ(r.steps, 200);
  EXPECT_EQ(progress_calls, 200);
  EXPECT_EQ(count_lines(telemetry_file(dir, "store")), 1 + 201);
  const TrajectoryCheckpoint c = read_trajectory_checkpoint(trajectory_checkpoint_file(dir));
  EXPECT_EQ(c.step, 200);
  const double drop = 0.5 * constants::g0 * 4.0;
  EXPECT_NEAR(c.bodies[0].state.main.position.y, -drop, 1e-10 * drop);
}

// Stops at the ground: 10 m of fall in vacuum take sqrt(2 h / g) = 1.428 s; the run stops on the first step
// at or below altitude 0.
TEST(TrajectoryRun, StopsAtTheGround) {
  TrajectoryConfig c = vacuum(100.0);
  c.atmosphere.release_altitude = 10.0;
  RunContext ctx;
  ctx.output_dir = fresh_dir("ground");
  const TrajectoryResult r = run_trajectory(c, ctx);
  EXPECT_EQ(r.stop_reason, "ground");
  EXPECT_NEAR(r.time, std::sqrt(2.0 * 10.0 / constants::g0), c.dt);
}

// Stops when Mach falls below a value: a store thrown upstream in still air slows down under drag.
TEST(TrajectoryRun, StopsBelowAMachNumber) {
  TrajectoryConfig c = vacuum(100.0);
  c.gravity.g0 = 0.0;
  TrajectoryBody& b = c.bodies.front();
  b.loads = LoadSource::aero_table;
  b.aero_table = small_table();
  b.aero_reference = {0.5, 0.5, b.body.cg};
  b.velocity = {-300.0, 0.0, 0.0};  // nose first (body x is aft)
  c.stop_below_mach = 0.5;
  RunContext ctx;
  ctx.output_dir = fresh_dir("mach");
  const TrajectoryResult r = run_trajectory(c, ctx);
  EXPECT_EQ(r.stop_reason, "Mach below 0.5");
  EXPECT_LT(r.time, 100.0);
}

// The store is held at rest until release, then the ejectors push it: with a time table of constant force
// F over T, the CG velocity gains F T / m along the ejector direction (gravity off, point through the CG so
// no moment), exactly, since the step is split at the end time.
TEST(TrajectoryRun, HeldUntilReleaseThenEjected) {
  TrajectoryConfig c = vacuum(0.3);
  c.gravity.g0 = 0.0;
  c.dt = 1e-3;
  TrajectoryBody& b = c.bodies.front();
  b.release_time = 0.1;
  motion::Ejector e;
  e.point = b.body.cg;
  e.direction = {0.0, -1.0, 0.0};
  e.table = motion::EjectorTable::force_vs_time;
  e.abscissa = {0.0, 1.0};
  e.force = {9000.0, 9000.0};
  e.end_time = 0.0505;  // not a multiple of dt: the step is split there
  b.ejectors = {e};
  c.checkpoint_every = 50;
  RunContext ctx;
  ctx.output_dir = fresh_dir("eject");
  run_trajectory(c, ctx);
  const TrajectoryCheckpoint ck = read_trajectory_checkpoint(trajectory_checkpoint_file(ctx.output_dir));
  const double dv = 9000.0 * 0.0505 / 900.0;
  // Piecewise constant loads on split steps: RK4 exact to round-off.
  EXPECT_NEAR(ck.bodies[0].state.main.velocity.y, -dv, 1e-12);
  EXPECT_FALSE(ck.bodies[0].ejectors[0].active);
  // Position: at rest until 0.1 s, accelerated for 0.0505 s, then coasting to 0.3 s.
  const double a = 9000.0 / 900.0, te = 0.0505;
  EXPECT_NEAR(ck.bodies[0].state.main.position.y, -(0.5 * a * te * te + dv * (0.3 - 0.1 - te)), 1e-12);
}

// A stroke table ends when the ejector point has moved its stroke length: by work and energy the store then
// has v = sqrt(2 F L / m) for a constant force; the end is located inside its step (issue 7; before, at the
// step's end, overshooting by up to F dt / m), so RK4 on the constant-force piece is exact to round-off.
TEST(TrajectoryRun, StrokeEjectorEndsAtItsStrokeLength) {
  TrajectoryConfig c = vacuum(0.5);
  c.gravity.g0 = 0.0;
  c.dt = 1e-4;
  TrajectoryBody& b = c.bodies.front();
  motion::Ejector e;
  e.point = b.body.cg + Vec3{0.0, 0.3, 0.0};  // on the CG line along y: no moment
  e.direction = {0.0, -1.0, 0.0};
  e.table = motion::EjectorTable::force_vs_stroke;
  e.abscissa = {0.0, 0.2};
  e.force = {18000.0, 18000.0};
  e.stroke_length = 0.1;
  b.ejectors = {e};
  RunContext ctx;
  ctx.output_dir = fresh_dir("stroke");
  run_trajectory(c, ctx);
  const TrajectoryCheckpoint ck = read_trajectory_checkpoint(trajectory_checkpoint_file(ctx.output_dir));
  const double v = std::sqrt(2.0 * 18000.0 * 0.1 / 900.0);
  EXPECT_NEAR(-ck.bodies[0].state.main.velocity.y, v, 1e-12 * v);
  EXPECT_EQ(ck.bodies[0].state.main.omega, Vec3{});
}

// Stopping and restarting from the checkpoint gives the same run, bit for bit: the final checkpoint and
// the telemetry files are byte-identical to those of an uninterrupted run.
TEST(TrajectoryRun, RestartContinuesBitForBit) {
  RunContext whole;
  whole.output_dir = fresh_dir("whole");
  const TrajectoryResult rw = run_trajectory(everything(0.4), whole);
  RunContext first;
  first.output_dir = fresh_dir("first");
  run_trajectory(everything(0.173), first);
  RunContext second;
  second.output_dir = fresh_dir("second");
  second.restart_from = trajectory_checkpoint_file(first.output_dir);
  const TrajectoryResult rs = run_trajectory(everything(0.4), second);
  EXPECT_EQ(rw.steps, rs.steps);
  const std::string a = slurp(trajectory_checkpoint_file(whole.output_dir));
  const std::string b = slurp(trajectory_checkpoint_file(second.output_dir));
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "final checkpoints differ";
  const std::string ta = slurp(telemetry_file(whole.output_dir, "store"));
  const std::string tb = slurp(telemetry_file(second.output_dir, "store"));
  EXPECT_EQ(count_lines(telemetry_file(whole.output_dir, "store")), 1 + 401);
  EXPECT_TRUE(ta == tb) << "telemetry differs";
  // The run really did something: released, ejected, fins moved.
  const TrajectoryCheckpoint c = read_trajectory_checkpoint(trajectory_checkpoint_file(whole.output_dir));
  EXPECT_TRUE(c.bodies[0].released);
  EXPECT_GT(norm(c.bodies[0].state.main.velocity), 1.0);
  EXPECT_NE(c.bodies[0].state.components[2].angle, 0.0);
}

TEST(TrajectoryRun, RefusesACheckpointOfAnotherCase) {
  RunContext first;
  first.output_dir = fresh_dir("other1");
  run_trajectory(vacuum(0.1), first);
  RunContext second;
  second.output_dir = fresh_dir("other2");
  second.restart_from = trajectory_checkpoint_file(first.output_dir);
  EXPECT_THROW(run_trajectory(everything(0.2), second), InputError);
}

// A run that blows up stops with RunError naming the body and the step, and leaves the last good state.
TEST(TrajectoryRun, NonFiniteMotionIsARunErrorWithTheLastGoodCheckpoint) {
  TrajectoryConfig c = vacuum(1.0);
  motion::Ejector e;
  e.point = c.bodies[0].body.cg + Vec3{1.0, 0.0, 0.0};
  e.direction = {0.0, -1.0, 0.0};
  e.abscissa = {0.0, 1.0};
  e.force = {1e306, 1e306};  // overflows the rates to infinity within a step
  c.bodies[0].ejectors = {e};
  RunContext ctx;
  ctx.output_dir = fresh_dir("nan");
  try {
    run_trajectory(c, ctx);
    FAIL() << "no RunError";
  } catch (const RunError& err) {
    EXPECT_NE(std::string(err.what()).find("no longer finite"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("\"store\""), std::string::npos) << err.what();
  }
  const TrajectoryCheckpoint ck = read_trajectory_checkpoint(trajectory_checkpoint_file(ctx.output_dir));
  EXPECT_TRUE(std::isfinite(ck.bodies[0].state.main.omega.z));
}

TEST(TrajectoryRun, SummaryNamesTheBodyAndItsParts) {
  const std::string s = summarize(everything(1.0));
  EXPECT_NE(s.find("body \"store\""), std::string::npos) << s;
  EXPECT_NE(s.find("component \"fin3\": 3 kg, free hinge"), std::string::npos) << s;
  EXPECT_NE(s.find("ejector \"aft\": force vs time"), std::string::npos) << s;
}
