// Small pitch oscillation on aerodynamic tables (issue 4, verification): a store with Cm_alpha < 0 and
// Cm_q < 0, pitched and let go in a steady stream, must oscillate with the frequency and damping ratio of
// the linear second-order equation
//     I theta'' = q S L (Cm_alpha theta + Cm_q (L / 2V) theta').
// The run goes through the whole trajectory mode (run_trajectory, telemetry CSV) and the frequency and the
// damping ratio are measured from the written pitch history (zero crossings, successive extrema), never
// taken from the formula.
//
// Holding speed and density constant honestly: the table has CA = CN = 0, so the aerodynamic force is
// exactly zero, gravity is off and the atmosphere is the constant model, so the CG stays at rest in the
// inertial frame while the air streams past at V (the test checks that it does). Then the angle of attack
// is exactly the pitch angle (alpha = atan2(w, u) with (u, w) = V (cos theta, sin theta)), the pitch rate
// is exactly theta', and with the table linear in alpha_t and a diagonal inertia (pitch about a principal
// axis, so no gyroscopic coupling) the model's pitch equation is the linear equation above, not an
// approximation of it. The yaw moment of inertia differs from the pitch one by 30 %, so taking the wrong
// axis would show.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"
#include "coupling/trajectory_run.hpp"
#include "io/csv_table.hpp"

using namespace freeflight;
using namespace freeflight::coupling;
namespace fs = std::filesystem;

namespace {

constexpr double cm_alpha = -6.0;        // per rad
constexpr double cm_q = -400.0;          // per rad of q L / (2V)
constexpr double pitch_inertia = 800.0;  // kg m^2, about the G&C y axis (the grid z axis)
constexpr double speed = 240.0;          // m/s
constexpr double area = 0.166;           // m^2
constexpr double length = 0.46;          // m

// Cm linear in alpha_t through 0, CA = CN = 0, damping constant in Mach: bilinear interpolation reproduces
// it exactly, so the table adds no error.
motion::AeroTable pitch_table() {
  motion::AeroTable t;
  t.mach = {0.2, 1.2};
  t.alpha_total = {0.0, 0.2, 0.5};
  for (std::size_t i = 0; i < t.mach.size(); ++i)
    for (const double a : t.alpha_total) t.coefficients.push_back({0.0, 0.0, 0.0, 0.0, cm_alpha * a, 0.0});
  t.damping_mach = {0.2, 1.2};
  t.damping = {{-5.0, cm_q, cm_q}, {-5.0, cm_q, cm_q}};
  return t;
}

TrajectoryConfig pitch_case(double theta0) {
  TrajectoryConfig c;
  TrajectoryBody b;
  b.body.name = "store";
  // Grid axes x aft, y up, z left: G&C pitch (y right) is about grid -z, yaw about grid -y.
  b.body.main = {900.0, motion::inertia_tensor(30.0, 1.3 * pitch_inertia, pitch_inertia, 0.0, 0.0, 0.0)};
  b.body.cg = {1.5, 0.0, 0.0};
  b.attitude = Quat::from_matrix(cfd_to_gandc * to_matrix(Euler321{0.0, theta0, 0.0}) * cfd_to_gandc);
  b.loads = LoadSource::aero_table;
  b.aero_table = pitch_table();
  b.aero_reference = {area, length, b.body.cg};
  c.bodies.push_back(b);
  c.atmosphere = {motion::AtmosphereModel::constant, 3000.0};
  c.gravity.g0 = 0.0;
  c.air_velocity = free_stream_velocity(speed, 0.0, 0.0);
  c.dt = 1e-3;
  c.end_time = 8.0;
  c.stop_at_ground = false;
  return c;
}

struct Column {
  const io::CsvData& d;
  int i;
  double operator[](std::size_t row) const { return d.rows[row][static_cast<std::size_t>(i)]; }
};

Column column(const io::CsvData& d, const std::string& name) {
  const int i = d.column(name);
  EXPECT_GE(i, 0) << "no column " << name;
  return {d, std::max(i, 0)};
}

}  // namespace

TEST(PitchOscillation, FrequencyAndDampingMatchTheLinearSecondOrderSolution) {
  using constants::deg;
  const double theta0 = 2.0 * deg;
  const TrajectoryConfig cfg = pitch_case(theta0);
  RunContext ctx;
  ctx.output_dir = fs::temp_directory_path() / "ff_test_pitch_oscillation";
  fs::remove_all(ctx.output_dir);
  fs::create_directories(ctx.output_dir);
  const TrajectoryResult r = run_trajectory(cfg, ctx);
  ASSERT_EQ(r.stop_reason, "end time");

  const io::CsvData d = io::read_csv(telemetry_file(ctx.output_dir, "store"));
  const Column t = column(d, "time_s"), pitch = column(d, "pitch_deg"), yaw = column(d, "yaw_deg"),
               roll = column(d, "roll_deg"), mach = column(d, "mach");
  const Column x = column(d, "x_m"), y = column(d, "y_m"), z = column(d, "z_m");
  const std::size_t n = d.rows.size();
  ASSERT_EQ(n, 8001u);

  // The set-up holds: CG at rest (zero force, zero gravity), constant Mach, motion in the pitch plane.
  const double mach0 = mach[0];
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_LT(std::abs(x[k]) + std::abs(y[k]) + std::abs(z[k]), 1e-12) << "CG moved at t = " << t[k];
    ASSERT_NEAR(mach[k], mach0, 1e-13) << "Mach changed at t = " << t[k];
    ASSERT_LT(std::abs(yaw[k]) + std::abs(roll[k]), 1e-9) << "left the pitch plane at t = " << t[k];
  }

  // Zero crossings by linear interpolation between rows. Near a crossing theta'' = -2 zeta wn theta', so
  // the interpolation error in time is about dt^2 zeta wn / 4 ~ 1e-7 s, 1e-7 of the period.
  std::vector<double> crossings;
  for (std::size_t k = 1; k < n; ++k)
    if ((pitch[k - 1] > 0.0) != (pitch[k] > 0.0))
      crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * pitch[k - 1] / (pitch[k - 1] - pitch[k]));
  // Interior extrema: the vertex of the parabola through the three rows around each local extremum of
  // |theta|. Successive extrema of a damped oscillation are half a damped period apart and their magnitudes
  // fall by exp(-zeta wn Td / 2) exactly; the vertex estimate errs by ~(wn dt)^4 ~ 1e-10 relative.
  std::vector<double> extrema;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double a = std::abs(pitch[k - 1]), b = std::abs(pitch[k]), c = std::abs(pitch[k + 1]);
    if (b > a && b >= c) extrema.push_back(b + (c - a) * (c - a) / (8.0 * (2.0 * b - a - c)));
  }
  ASSERT_GE(crossings.size(), 8u);
  ASSERT_GE(extrema.size(), 8u);

  const double damped_period = 2.0 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double omega_d_measured = 2.0 * constants::pi / damped_period;
  const double log_decrement = std::log(extrema.front() / extrema.back()) / double(extrema.size() - 1);
  const double zeta_measured = log_decrement / std::hypot(constants::pi, log_decrement);

  // The linear second-order solution for this configuration.
  const double rho = cfg.atmosphere.at(cfg.atmosphere.release_altitude).density;
  const double qsl = 0.5 * rho * speed * speed * area * length;
  const double omega_n = std::sqrt(-qsl * cm_alpha / pitch_inertia);
  const double zeta = -qsl * cm_q * (length / (2.0 * speed)) / (2.0 * pitch_inertia * omega_n);
  const double omega_d = omega_n * std::sqrt(1.0 - zeta * zeta);

  const double err_freq = omega_d_measured / omega_d - 1.0;
  const double err_zeta = zeta_measured / zeta - 1.0;
  std::printf("pitch oscillation: %zu crossings, %zu extrema\n", crossings.size(), extrema.size());
  std::printf("  damped frequency: measured %.9f rad/s, linear %.9f rad/s, rel. error %.3e\n",
              omega_d_measured, omega_d, err_freq);
  std::printf("  damping ratio:    measured %.9f,       linear %.9f,       rel. error %.3e\n", zeta_measured,
              zeta, err_zeta);
  // Issue 4 asks for 0.5 %. The model's equation is the linear one (see the top), so what remains is RK4's
  // error at wn dt = 0.004 (~1e-10) and the measurement's (~1e-7): a wrong sign, a factor 2 in L/(2V) or the
  // yaw inertia taken for the pitch one moves either figure by 14 % or more.
  EXPECT_LT(std::abs(err_freq), 5e-3);
  EXPECT_LT(std::abs(err_zeta), 5e-3);
  // The history starts where the deck put it.
  EXPECT_NEAR(pitch[0], theta0 / deg, 1e-12);
}
