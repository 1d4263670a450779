// Ejectors in a trajectory run (issue 7): the impulse is exact to the integrator's order (the steps are
// split where the force has a corner or a jump, stroke events located inside the step), the first
// telemetry row of a store released at t = 0 is the released store, and the ejectors' states are
// telemetry columns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/constants.hpp"
#include "coupling/trajectory_checkpoint.hpp"
#include "coupling/trajectory_run.hpp"
#include "io/csv_table.hpp"
#include "test_files.hpp"

using namespace freeflight;
using namespace freeflight::coupling;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) { return test::scratch_dir("ff_test_ejector_impulse_", name); }

constexpr double mass = 900.0;

// A 900 kg store in vacuum without gravity, its ejector pushing through the CG along -y (no moment).
TrajectoryConfig pushed(const motion::Ejector& e, double dt, double end_time) {
  TrajectoryConfig c;
  TrajectoryBody b;
  b.body.name = "store";
  b.body.main = {mass, motion::inertia_tensor(30.0, 400.0, 410.0, 0.0, 0.0, 0.0)};
  b.body.cg = {1.5, 0.0, 0.0};
  motion::Ejector ej = e;
  ej.point = b.body.cg + Vec3{0.0, 0.3, 0.0};
  ej.direction = {0.0, -1.0, 0.0};
  b.ejectors = {ej};
  c.bodies.push_back(b);
  c.atmosphere = {motion::AtmosphereModel::constant, 3000.0};
  c.gravity.g0 = 0.0;
  c.dt = dt;
  c.end_time = end_time;
  return c;
}

double final_speed(const TrajectoryConfig& c, const std::string& tag) {
  RunContext ctx;
  ctx.output_dir = fresh_dir(tag);
  run_trajectory(c, ctx);
  const TrajectoryCheckpoint ck = read_trajectory_checkpoint(trajectory_checkpoint_file(ctx.output_dir));
  return -ck.bodies[0].state.main.velocity.y;
}

// A stroke table with a corner at 0.03 m that ends (the force jumps from 32 kN to 0) at its stroke length
// 0.08 m, inside a step for every dt below.
motion::Ejector stroke_table() {
  motion::Ejector e;
  e.name = "fwd";
  e.table = motion::EjectorTable::force_vs_stroke;
  e.abscissa = {0.0, 0.03, 0.1};
  e.force = {40000.0, 37000.0, 30000.0};
  e.stroke_length = 0.08;
  return e;
}

// Work and energy: m v^2 / 2 = integral of F over the stroke (the trapezoids of the table up to 0.08 m).
double stroke_table_speed() {
  const double f_end = 37000.0 + (0.08 - 0.03) / 0.07 * (30000.0 - 37000.0);
  const double work = 0.5 * (40000.0 + 37000.0) * 0.03 + 0.5 * (37000.0 + f_end) * 0.05;
  return std::sqrt(2.0 * work / mass);
}

}  // namespace

// Before, the stroke end was found at the end of the step that crossed it (first order in dt: +0.1 % at
// 1 ms) and the corner lay inside a step; now both are located and the final speed converges at RK4's
// fourth order to the exact speed.
TEST(EjectorImpulse, StrokeTableSpeedConvergesAtFourthOrder) {
  const double exact = stroke_table_speed();
  std::vector<double> err;
  for (const double dt : {8e-3, 4e-3, 2e-3}) {
    err.push_back(std::abs(final_speed(pushed(stroke_table(), dt, 0.2), "order") - exact));
    std::printf("dt %.0e s: final speed error %.3e m/s (exact %.12f)\n", dt, err.back(), exact);
  }
  for (std::size_t i = 0; i + 1 < err.size(); ++i) {
    const double order = std::log2(err[i] / err[i + 1]);
    // Measured 4.8 and 5.0 (errors 1.1e-7, 3.9e-9, 1.2e-10 m/s); 3.5 leaves room for round-off.
    EXPECT_GT(order, 3.5) << "dt " << 8e-3 / double(1 << i) << ": " << err[i] << " -> " << err[i + 1];
  }
  // At 1 ms (the 0.1 %) the error is at round-off level relative to the speed.
  EXPECT_LT(std::abs(final_speed(pushed(stroke_table(), 1e-3, 0.2), "ms") - exact), 1e-9 * exact);
}

// A time table with corners at 0.02 s and 0.05 s, ending at 0.045 s where its force jumps to 0: the steps
// (7 ms: 0.02 s and 0.045 s lie at 6/7 and 3/7 of a step) are split at each, and RK4 integrates the linear
// pieces exactly.
TEST(EjectorImpulse, TimeTableCornersAreStepBreaks) {
  motion::Ejector e;
  e.name = "aft";
  e.table = motion::EjectorTable::force_vs_time;
  e.abscissa = {0.0, 0.02, 0.05};
  e.force = {9000.0, 12000.0, 6000.0};
  e.end_time = 0.045;
  const double f_end = 12000.0 + (0.045 - 0.02) / 0.03 * (6000.0 - 12000.0);
  const double impulse = 0.5 * (9000.0 + 12000.0) * 0.02 + 0.5 * (12000.0 + f_end) * 0.025;
  EXPECT_NEAR(final_speed(pushed(e, 7e-3, 0.09), "time"), impulse / mass, 1e-13);
}

// Released at t = 0: the first telemetry row is the released store, moving at its release velocity and
// rates with the ejector pushing (before, it showed the held store: speed and rates 0). Then the ejector
// columns follow its stroke: pushing with the table's force until the stroke length, ended after.
TEST(EjectorImpulse, FirstRowIsTheReleasedStoreAndEjectorColumnsFollowTheStroke) {
  TrajectoryConfig c = pushed(stroke_table(), 1e-3, 0.1);
  TrajectoryBody& b = c.bodies.front();
  b.velocity = {3.0, -2.0, 1.0};
  b.omega = {0.2, 0.0, 0.0};
  RunContext ctx;
  ctx.output_dir = fresh_dir("telemetry");
  run_trajectory(c, ctx);
  const io::CsvData t = io::read_csv(telemetry_file(ctx.output_dir, "store"));
  const auto at = [&](std::size_t row, const char* col) {
    const int i = t.column(col);
    EXPECT_GE(i, 0) << col;
    return t.rows[row][std::size_t(i)];
  };
  const double deg = constants::deg;
  EXPECT_NEAR(std::hypot(at(0, "vx_m_s"), at(0, "vy_m_s"), at(0, "vz_m_s")), norm(b.velocity), 1e-12);
  EXPECT_NEAR(std::hypot(at(0, "p_deg_s"), at(0, "q_deg_s"), at(0, "r_deg_s")) * deg, 0.2, 1e-12);
  EXPECT_EQ(at(0, "ejector_fwd_phase"), 1.0);
  EXPECT_EQ(at(0, "ejector_fwd_stroke_m"), 0.0);
  EXPECT_NEAR(at(0, "ejector_fwd_force_N"), 40000.0, 1e-9);
  // In vacuum the ejector is the only load.
  EXPECT_NEAR(std::hypot(at(0, "Fx_N"), at(0, "Fy_N"), at(0, "Fz_N")), 40000.0, 1e-9);
  bool ended = false;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double x = at(r, "ejector_fwd_stroke_m"), phase = at(r, "ejector_fwd_phase");
    if (phase == 1.0) {
      EXPECT_FALSE(ended) << r;
      EXPECT_LT(x, 0.08) << r;
      EXPECT_NEAR(at(r, "ejector_fwd_force_N"), motion::ejector_table_force(stroke_table(), x), 1e-8) << r;
    } else {
      EXPECT_EQ(phase, 2.0) << r;
      EXPECT_GE(x, 0.08) << r;
      EXPECT_EQ(at(r, "ejector_fwd_force_N"), 0.0) << r;
      ended = true;
    }
  }
  EXPECT_TRUE(ended);
}

// Held until release at 0.05 s: phase 0 with no force before, then pushing.
TEST(EjectorImpulse, EjectorColumnsShowTheHeldStore) {
  TrajectoryConfig c = pushed(stroke_table(), 1e-2, 0.1);
  c.bodies.front().release_time = 0.05;
  RunContext ctx;
  ctx.output_dir = fresh_dir("held");
  run_trajectory(c, ctx);
  const io::CsvData t = io::read_csv(telemetry_file(ctx.output_dir, "store"));
  const std::size_t phase = std::size_t(t.column("ejector_fwd_phase"));
  const std::size_t force = std::size_t(t.column("ejector_fwd_force_N"));
  ASSERT_EQ(t.rows.size(), 11u);
  for (std::size_t r = 0; r < 5; ++r) {
    EXPECT_EQ(t.rows[r][phase], 0.0) << r;
    EXPECT_EQ(t.rows[r][force], 0.0) << r;
  }
  EXPECT_EQ(t.rows[5][phase], 1.0);
  EXPECT_NEAR(t.rows[5][force], 40000.0, 1e-9);
}
