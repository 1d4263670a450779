// The coupled free flight (coupling/free_flight_run.cpp) on the smallest case that has every piece: a
// sphere on one O-grid (a wall inside, a far field outside, two polar axes) whose grid is the store's, in
// a dimensional Mach 0.6 stream, the 6-DOF driven by its loads.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "coupling/free_flight.hpp"
#include "io/csv_table.hpp"
#include "test_files.hpp"

namespace freeflight {
namespace {

using coupling::FlowBlockConfig;
using coupling::FreeFlightConfig;
using flow::BcKind;
using flow::Side;

constexpr double kLength = 0.5;  // m: the sphere's radius is 0.5 L_ref = 0.25 m

FreeFlightConfig sphere_flight(coupling::FreeFlightMode mode) {
  FreeFlightConfig c;
  coupling::FlowConfig& f = c.flow;
  f.title = "sphere";
  f.freestream.mach = 0.6;
  f.scales.dimensional = true;
  f.scales.length = kLength;
  const motion::AtmosphereState air = motion::us1976(6096.0);
  f.scales.density = air.density;
  f.scales.speed_of_sound = air.speed_of_sound;
  f.scales.temperature = air.temperature;
  f.output.vtk = false;
  f.output.plot3d = false;
  f.output.checkpoint_minutes = 0.0;
  FlowBlockConfig bc;
  bc.source = coupling::BlockSource::sphere;
  bc.sphere.cells = {6, 12, 16};
  const IndexBox all{{0, 0, 0}, bc.sphere.cells};
  bc.boundaries = {{BcKind::tangent_wall, Side::imin, all, 0},
                   {BcKind::farfield, Side::imax, all},
                   {BcKind::polar_axis, Side::jmin, all},
                   {BcKind::polar_axis, Side::jmax, all}};
  f.blocks = {bc};
  f.time.integrator = flow::Integrator::bdf2;
  f.time.controls.dt = 2.0;  // flow units: 2 x 0.5 m / 316 m/s = 3.2 ms
  f.time.controls.newton = 2;
  f.time.controls.inner = 4;
  f.time.steps = 1000;
  coupling::FlowBodyConfig body;
  body.name = "ball";
  body.blocks = {0};
  body.reference_point = {0.0, 0.0, 0.0};
  body.reference_area = constants::pi * 0.25;
  body.reference_length = 1.0;
  f.bodies = {body};
  if (mode == coupling::FreeFlightMode::pinned) f.frame.follow_body = 0;

  coupling::FreeFlightStore s;
  s.flow_body = 0;
  coupling::TrajectoryBody& b = s.motion;
  b.body.name = "ball";
  b.body.main.mass = 2.0;  // kg: light, so that its loads move it visibly in a few steps
  b.body.main.inertia = motion::inertia_tensor(0.02, 0.02, 0.02, 0.0, 0.0, 0.0);
  b.body.cg = {0.0, 0.0, 0.0};
  b.attitude = Quat{};
  c.stores = {s};
  c.mode = mode;
  c.atmosphere.model = motion::AtmosphereModel::constant;
  c.atmosphere.release_altitude = 6096.0;
  const Vec5 w = coupling::freestream_state(f.freestream);
  c.air_velocity = Vec3{w[1], w[2], w[3]} * f.scales.speed_of_sound;
  c.end_time = 6 * 2.0 * f.scales.time();  // 6 steps
  return c;
}

coupling::FreeFlightResult fly(const FreeFlightConfig& c, const std::filesystem::path& dir,
                               const std::filesystem::path& restart = {}) {
  coupling::RunContext ctx;
  ctx.output_dir = dir;
  ctx.restart_from = restart;
  ctx.quiet = true;
  return coupling::run_free_flight(c, ctx);
}

io::CsvData history(const std::filesystem::path& dir) {
  return io::read_csv(coupling::motion_history_file(dir, "ball"));
}

double column(const io::CsvData& d, std::size_t row, const std::string& name) {
  const auto it = std::find(d.columns.begin(), d.columns.end(), name);
  EXPECT_NE(it, d.columns.end()) << name;
  return d.rows.at(row).at(std::size_t(it - d.columns.begin()));
}

// With the loads off the store falls as in vacuum: the trajectory run's answer on the same steps (same
// integrator, the ejector's impulse included). Flight time is the flow's time in seconds, so the two
// clocks differ by round-off: 1e-12 relative.
TEST(FreeFlight, BallisticEqualsTheTrajectoryRun) {
  FreeFlightConfig c = sphere_flight(coupling::FreeFlightMode::translating);
  c.apply_loads = false;
  motion::Ejector e;
  e.name = "push";
  e.point = {0.0, 0.1, 0.0};
  e.direction = {0.0, -1.0, 0.0};
  e.table = motion::EjectorTable::force_vs_time;
  e.abscissa = {0.0, 0.01};
  e.force = {200.0, 200.0};
  e.end_time = 0.01;
  c.stores[0].motion.ejectors = {e};
  const auto dir = test::scratch_dir("ff_", "ballistic");
  fly(c, dir);

  coupling::TrajectoryConfig t;
  t.bodies = {c.stores[0].motion};
  t.atmosphere = c.atmosphere;
  t.gravity = c.gravity;
  t.air_velocity = c.air_velocity;
  t.dt = c.flow.time.controls.dt * c.flow.scales.time();
  t.end_time = 6 * t.dt;
  t.stop_at_ground = false;
  coupling::RunContext ctx;
  ctx.output_dir = test::scratch_dir("ff_", "ballistic_traj");
  coupling::run_trajectory(t, ctx);

  const io::CsvData a = io::read_csv(coupling::telemetry_file(dir, "ball"));
  const io::CsvData b = io::read_csv(coupling::telemetry_file(ctx.output_dir, "ball"));
  ASSERT_EQ(a.rows.size(), 7u);
  ASSERT_EQ(b.rows.size(), 7u);
  for (const char* col : {"x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "pitch_deg", "q_deg_s"})
    for (std::size_t r = 0; r < a.rows.size(); ++r)
      EXPECT_NEAR(column(a, r, col), column(b, r, col), 1e-12 * (1.0 + std::abs(column(b, r, col))))
          << col << " row " << r;
  // It did fall (z is down in the G&C frame) and the ejector did push: 6 steps of 3.2 ms, 100 m/s^2 of
  // push for 10 ms (about 7 mm) and gravity (2 mm).
  EXPECT_GT(column(a, 6, "z_m"), 0.005);
}

// One O-grid that moves with the store: pinned (the grid at rest in C, C moving with the CG) and
// translating (the grid moving through I) are the same problem in coordinates shifted by X_C, so their
// loads and motion agree to round-off (the translation changes the vertex coordinates' last bits).
TEST(FreeFlight, PinnedEqualsTranslatingOnOneMovingGrid) {
  const auto pd = test::scratch_dir("ff_", "pinned");
  const auto td = test::scratch_dir("ff_", "translating");
  fly(sphere_flight(coupling::FreeFlightMode::pinned), pd);
  fly(sphere_flight(coupling::FreeFlightMode::translating), td);
  const io::CsvData p = history(pd), t = history(td);
  ASSERT_EQ(p.rows.size(), 7u);
  ASSERT_EQ(t.rows.size(), 7u);
  for (std::size_t r = 0; r < p.rows.size(); ++r) {
    for (const char* col : {"x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "Fx_N", "Fy_N", "Fz_N"})
      EXPECT_NEAR(column(p, r, col), column(t, r, col), 1e-9 * (1.0 + std::abs(column(t, r, col))))
          << col << " row " << r;
    // Pinned: C follows the CG exactly; translating: C is I.
    EXPECT_EQ(column(p, r, "XC_m"), column(p, r, "x_m") - column(p, 0, "x_m"));
    EXPECT_EQ(column(t, r, "XC_m"), 0.0);
  }
  // The drag pushes it downstream (+x, the air's direction) and gravity pulls it down.
  EXPECT_GT(column(p, 6, "vx_m_s"), 0.0);
  EXPECT_LT(column(p, 6, "vy_m_s"), 0.0);
}

// The loads drive the motion: with the loads frozen over a step, a store without components gains
// exactly (F / m + g) dt of velocity in it (RK4 integrates a constant acceleration exactly).
TEST(FreeFlight, FrozenLoadsMoveTheStore) {
  const FreeFlightConfig c = sphere_flight(coupling::FreeFlightMode::pinned);
  const auto dir = test::scratch_dir("ff_", "loads");
  fly(c, dir);
  const io::CsvData h = history(dir);
  const double m = c.stores[0].motion.body.main.mass;
  const double dt = c.flow.time.controls.dt * c.flow.scales.time();
  for (std::size_t r = 1; r < h.rows.size(); ++r) {
    const double ax = column(h, r - 1, "Fx_N") / m, ay = column(h, r - 1, "Fy_N") / m - constants::g0;
    EXPECT_NEAR(column(h, r, "vx_m_s") - column(h, r - 1, "vx_m_s"), ax * dt, 1e-9) << r;
    EXPECT_NEAR(column(h, r, "vy_m_s") - column(h, r - 1, "vy_m_s"), ay * dt, 1e-9) << r;
  }
  // The stream's drag on 0.2 m^2 at 37 kPa dynamic pressure is far from zero.
  EXPECT_GT(column(h, 3, "Fx_N"), 1.0);
}

// atmosphere = us1976: the far field the flow solves with follows the store's altitude. The sphere is
// released diving at 150 m/s, so that it drops about 2.4 m in the 6 steps (its drag slows the light
// sphere) and the 1976 density (scale height about 9 km at 6 km) grows by 2.7e-4 of itself; the history's far
// field must be the 1976 air at the altitude of each row (the flow took it at the step's poses, which are the
// row's with the motion updated once a step), and the constant atmosphere keeps the release air.
TEST(FreeFlight, Us1976FarFieldFollowsTheAltitude) {
  const auto far_field_rows = [](motion::AtmosphereModel model, const std::string& name) {
    FreeFlightConfig c = sphere_flight(coupling::FreeFlightMode::pinned);
    c.stores[0].motion.velocity = {0.0, -150.0, 0.0};
    c.atmosphere.model = model;
    const auto dir = test::scratch_dir("ff_", name);
    fly(c, dir);
    return history(dir);
  };
  const motion::AtmosphereState release = motion::us1976(6096.0);
  const io::CsvData h = far_field_rows(motion::AtmosphereModel::us1976, "us1976");
  ASSERT_EQ(h.rows.size(), 7u);
  for (std::size_t r = 0; r < h.rows.size(); ++r) {
    const motion::AtmosphereState air = motion::us1976(column(h, r, "altitude_m"));
    EXPECT_NEAR(column(h, r, "rho_inf_kg_m3"), air.density, 1e-12 * air.density) << "row " << r;
    EXPECT_NEAR(column(h, r, "p_inf_Pa"), air.pressure, 1e-12 * air.pressure) << "row " << r;
  }
  const double drop = column(h, 0, "altitude_m") - column(h, 6, "altitude_m");
  EXPECT_GT(drop, 2.0);
  EXPECT_GT(column(h, 6, "rho_inf_kg_m3") / release.density - 1.0, 2e-4);

  const io::CsvData k = far_field_rows(motion::AtmosphereModel::constant, "constant_air");
  for (std::size_t r = 0; r < k.rows.size(); ++r) {
    EXPECT_NEAR(column(k, r, "rho_inf_kg_m3"), release.density, 1e-14) << "row " << r;
    EXPECT_NEAR(column(k, r, "p_inf_Pa"), release.pressure, 1e-9) << "row " << r;
  }
  // The denser air pushes harder: the drag of the diving sphere at its last step is larger in the 1976
  // air than in the release air by about the density's change (measured: 2.9e-4 against 2.7e-4; the
  // flow near the sphere lags its far field by a few steps, and the two runs' motions differ a little).
  const double fx = column(h, 6, "Fx_N"), fx_const = column(k, 6, "Fx_N");
  const double denser = column(h, 6, "rho_inf_kg_m3") / release.density - 1.0;
  EXPECT_NEAR(fx / fx_const - 1.0, denser, 0.5 * denser);
}

// The motion re-integrated after every Newton sub-iteration with the loads averaged over the step (a
// trapezoid in place of the lagged loads). On this very light store (2 kg under kilonewtons of drag: its
// speed changes by 50 m/s in 20 ms) the lag matters: the velocity reached at t = 19 ms is compared with a
// run at a quarter of the step (measured: errors 6.04 and 2.54 m/s lagged at dt and dt/2, order 1.25;
// 1.93 and 0.54 m/s corrected, order 1.84).
TEST(FreeFlight, SubIteratedMotionRemovesTheLoadsLag) {
  const auto vx_at_end = [](double dt, coupling::MotionUpdate update, const std::string& name) {
    FreeFlightConfig c = sphere_flight(coupling::FreeFlightMode::pinned);
    c.flow.time.controls.newton = 3;
    c.flow.time.controls.dt = dt;
    c.motion_update = update;
    const auto dir = test::scratch_dir("ff_", name);
    fly(c, dir);
    const io::CsvData h = history(dir);
    return column(h, h.rows.size() - 1, "vx_m_s");
  };
  const double ref = vx_at_end(0.5, coupling::MotionUpdate::per_sub_iteration, "pc_ref");
  const double lag2 = vx_at_end(2.0, coupling::MotionUpdate::per_step, "lag2");
  const double lag1 = vx_at_end(1.0, coupling::MotionUpdate::per_step, "lag1");
  const double pc2 = vx_at_end(2.0, coupling::MotionUpdate::per_sub_iteration, "pc2");
  const double pc1 = vx_at_end(1.0, coupling::MotionUpdate::per_sub_iteration, "pc1");
  std::printf("vx at the end: reference %.6f; lagged %.6f %.6f; corrected %.6f %.6f\n", ref, lag2, lag1, pc2,
              pc1);
  EXPECT_LT(std::abs(pc2 - ref), std::abs(lag2 - ref));
  EXPECT_LT(std::abs(pc1 - ref), std::abs(lag1 - ref));
}

// A run stopped after 3 steps and restarted continues the same history, bit for bit.
TEST(FreeFlight, RestartContinuesBitForBit) {
  FreeFlightConfig c = sphere_flight(coupling::FreeFlightMode::pinned);
  const auto whole = test::scratch_dir("ff_", "whole");
  fly(c, whole);
  FreeFlightConfig first = c;
  first.flow.time.steps = 3;
  const auto part = test::scratch_dir("ff_", "part");
  const coupling::FreeFlightResult r = fly(first, part);
  EXPECT_EQ(r.flow.steps, 3);
  fly(c, part, r.flow.checkpoint);
  EXPECT_EQ(test::slurp(coupling::motion_history_file(part, "ball")),
            test::slurp(coupling::motion_history_file(whole, "ball")));
  EXPECT_EQ(test::slurp(coupling::telemetry_file(part, "ball")),
            test::slurp(coupling::telemetry_file(whole, "ball")));
  // The restart of a finished flight does nothing and writes nothing.
  const std::string before = test::slurp(coupling::motion_history_file(part, "ball"));
  const coupling::FreeFlightResult again = fly(c, part, r.flow.checkpoint);
  EXPECT_TRUE(again.flow.already_finished);
  EXPECT_EQ(test::slurp(coupling::motion_history_file(part, "ball")), before);
  // A deck with another mass is refused at the check, before anything is written.
  FreeFlightConfig heavier = c;
  heavier.stores[0].motion.body.main.mass *= 2.0;
  EXPECT_THROW(coupling::check_free_flight_restart(heavier, r.flow.checkpoint), InputError);
  EXPECT_NO_THROW(coupling::check_free_flight_restart(c, r.flow.checkpoint));
}

// The captive phase holds the store until its loads settle, then the flight starts; one that does not
// settle in max_steps stops the run with the standard deviations it reached.
TEST(FreeFlight, CaptivePhaseThenRelease) {
  FreeFlightConfig c = sphere_flight(coupling::FreeFlightMode::pinned);
  c.captive.enabled = true;
  c.captive.window = 3;
  c.captive.max_steps = 20;
  c.captive.force_limit = {1e6, 1e6, 1e6};
  c.captive.moment_limit = {1e6, 1e6, 1e6};
  const auto dir = test::scratch_dir("ff_", "captive");
  const coupling::FreeFlightResult r = fly(c, dir);
  EXPECT_EQ(r.captive_steps, 3);
  const io::CsvData h = history(dir);
  // Step 0 and the 3 captive steps held at the carriage (phase 0), then 6 of flight.
  ASSERT_EQ(h.rows.size(), 10u);
  for (std::size_t row = 0; row <= 3; ++row) {
    EXPECT_EQ(column(h, row, "phase"), 0.0);
    EXPECT_EQ(column(h, row, "y_m"), 0.0);
  }
  EXPECT_EQ(column(h, 4, "phase"), 2.0);
  EXPECT_LT(column(h, 9, "y_m"), 0.0);
  EXPECT_EQ(io::read_csv(coupling::telemetry_file(dir, "ball")).rows.size(), 7u);

  // Converged after 3 steps, but held for min_steps.
  FreeFlightConfig held = c;
  held.captive.min_steps = 5;
  EXPECT_EQ(fly(held, test::scratch_dir("ff_", "captive_min")).captive_steps, 5);

  c.captive.force_limit = {1e-30, 1e-30, 1e-30};
  c.captive.max_steps = 4;
  try {
    fly(c, test::scratch_dir("ff_", "captive_fail"));
    ADD_FAILURE() << "a captive phase that cannot converge must stop the run";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge in 4 steps"), std::string::npos) << e.what();
  }
}

// A translating store whose CG's sphere leaves its background's core is warned about once (the flow
// goes on: the stretched cells still hold it).
TEST(FreeFlight, ATranslatingStoreLeavingItsCoreIsWarnedOnce) {
  FreeFlightConfig c = sphere_flight(coupling::FreeFlightMode::translating);
  const Vec3 cg0 = c.stores[0].motion.origin + c.stores[0].motion.body.cg;
  // The sphere's bottom 1 mm above the core's: the fall of the first steps takes it out.
  c.stores[0].translating_core =
      coupling::BackgroundCore{cg0 - Vec3{10.0, 0.501, 10.0}, cg0 + Vec3{10.0, 10.0, 10.0}, 0.5};
  testing::internal::CaptureStderr();
  fly(c, test::scratch_dir("ff_", "core_left"));
  const std::string err = testing::internal::GetCapturedStderr();
  const std::string said =
      "store \"ball\" has left its translating background's uniform core: along y its CG";
  const std::size_t at = err.find(said);
  EXPECT_NE(at, std::string::npos) << err;
  EXPECT_EQ(err.find(said, at + 1), std::string::npos) << err;

  c.stores[0].translating_core->lo.y -= 1.0;  // room for the whole fall: no warning
  testing::internal::CaptureStderr();
  fly(c, test::scratch_dir("ff_", "core_kept"));
  EXPECT_EQ(testing::internal::GetCapturedStderr().find("has left"), std::string::npos);
}

// A component's grid moves with its store and its hinge: the velocity the kinematics give each of its
// points is the time derivative of the point's position (central differences of the poses, O(h^2): 1e-7
// relative at h = 1e-5 s), and its angular velocity the store's plus the hinge rate about the hinge axis.
TEST(FreeFlight, ComponentKinematicsAreThePosesDerivative) {
  motion::MultibodyDefinition def;
  def.main.mass = 10.0;
  def.cg = {1.0, 0.0, 0.0};
  motion::HingedComponent fin;
  fin.name = "fin";
  fin.mass.mass = 0.5;
  fin.cg = {1.8, 0.3, 0.1};
  fin.hinge_point = {1.7, 0.2, 0.0};
  fin.hinge_axis = normalized(Vec3{0.0, 0.5, 0.5});
  motion::MotionCycle cycle;
  cycle.motion_begins = 0.0;
  cycle.acceleration_ends = 0.15;
  cycle.deceleration_begins = 0.15;
  cycle.motion_ends = 0.3;
  cycle.max_rate = 0.9;
  fin.cycles = {cycle};
  def.components = {fin};
  ReferenceScales sc;
  sc.dimensional = true;
  sc.length = 0.4;
  sc.speed_of_sound = 310.0;
  // The store translates and turns steadily about a fixed axis (body axes = I axes at t = 0).
  const Vec3 v{200.0, -3.0, 1.0}, omega_body{0.3, -0.5, 0.8};
  const auto state_at = [&](double t) {
    motion::RigidBodyState m;
    m.position = Vec3{1.0, 0.0, 0.0} + v * t;
    m.velocity = v;
    m.attitude = Quat::from_axis_angle(normalized(omega_body), norm(omega_body) * t);
    m.omega = omega_body;  // about a fixed axis, body and I components of omega agree
    motion::MultibodyState s = motion::initial_state(def, m, t);
    motion::apply_prescribed(def, t, s);
    return s;
  };
  const double t = 0.07, h = 1e-5;  // inside the accelerating phase: the hinge rate changes
  const motion::BodyKinematics k = coupling::store_body_kinematics(def, state_at(t), 0, sc);
  const motion::BodyKinematics kp = coupling::store_body_kinematics(def, state_at(t + h), 0, sc);
  const motion::BodyKinematics km = coupling::store_body_kinematics(def, state_at(t - h), 0, sc);
  const double h_flow = h / sc.time();
  for (const Vec3& grid_point : {Vec3{1.8, 0.3, 0.1} / sc.length, Vec3{2.2, 0.6, -0.2} / sc.length}) {
    const Vec3 x = k.pose.apply(grid_point);
    const Vec3 fd = (kp.pose.apply(grid_point) - km.pose.apply(grid_point)) / (2.0 * h_flow);
    const Vec3 u = k.velocity_at(x);
    EXPECT_LE(norm(u - fd), 1e-7 * norm(fd));
  }
  // The hinge rate is there: 0.9 rad/s x 0.07 / 0.15 of the way up its ramp.
  const Vec3 omega_i = to_matrix(state_at(t).main.attitude) * omega_body;
  EXPECT_NEAR(norm(k.omega / sc.time() - omega_i), 0.9 * 0.07 / 0.15, 1e-9);
  // The main body's kinematics alike.
  const motion::BodyKinematics b = coupling::store_body_kinematics(def, state_at(t), -1, sc);
  const motion::BodyKinematics bp = coupling::store_body_kinematics(def, state_at(t + h), -1, sc);
  const motion::BodyKinematics bm = coupling::store_body_kinematics(def, state_at(t - h), -1, sc);
  const Vec3 nose{0.0, 0.0, 0.0};
  const Vec3 fd = (bp.pose.apply(nose) - bm.pose.apply(nose)) / (2.0 * h_flow);
  EXPECT_LE(norm(b.velocity_at(b.pose.apply(nose)) - fd), 1e-7 * norm(fd));
}

}  // namespace
}  // namespace freeflight
