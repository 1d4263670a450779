// NASA's 6-DOF check cases 1-3 (Murri et al., NASA/TM-2015-218675; the inputs are in
// verification/reference/README.md): a dropped sphere without drag, a tumbling brick without damping and
// with damping, all from 30,000 ft at rest relative to the Earth, 30 s, in the 1976 atmosphere. The
// published runs (sim02 and sim05 of the report) model a rotating WGS-84 Earth with J2 gravity at latitude
// and longitude 0; freeflight has a flat, non-rotating Earth. What that allows:
//  - gravity: their local gravitation at release is 32.10653699 ft/s^2 and grows by 0.138 % over the
//    14,400 ft of fall; relative to the turning Earth the sphere also feels the centrifugal relief
//    omega_E^2 (R + h) = 0.1114 ft/s^2 (their velocity grows at 31.9951 ft/s^2 over the first 0.1 s). An
//    inverse-square law with the WGS-84 equatorial radius and mu chosen to give that effective value at
//    release follows theirs to ~1e-5 of g (the J2 and centrifugal terms change little over 4 km), so
//    altitude and down velocity should agree to a few hundredths of a foot and ft/s; we allow 0.5 ft and
//    0.05 ft/s.
//  - attitude: their Euler angles are relative to the local north-east-down frame, which turns with the
//    Earth by 7.29e-5 rad/s about north: 0.125 deg in 30 s (the non-rotating sphere "rolls" -0.125 deg in
//    their data). The rotation between our attitude and theirs must therefore stay below that plus
//    integration differences: we allow 0.2 deg. Individual Euler angles differ by about the same away from
//    gimbal lock; near +-90 deg of pitch, yaw and roll are ill-conditioned, so the comparison uses the angle
//    of the relative rotation, which is not.
// Reached (printed by the tests): altitude within 0.001 ft, down velocity within 1e-4 ft/s, attitude within
// 0.126 deg of sim05 (the Earth's turn) in all three cases.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"
#include "coupling/trajectory_run.hpp"

using namespace freeflight;
using namespace freeflight::coupling;
namespace fs = std::filesystem;
using constants::deg;
using constants::foot;

namespace {

const fs::path reference_dir = fs::path(FREEFLIGHT_REFERENCE_DIR) / "nesc";

// A CSV with a header row, as columns by name.
std::map<std::string, std::vector<double>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string n;
    while (std::getline(ss, n, ',')) names.push_back(n);
  }
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string v;
    for (std::size_t i = 0; i < names.size() && std::getline(ss, v, ','); ++i)
      if (!names[i].empty()) cols[names[i]].push_back(std::stod(v));
  }
  return cols;
}

// Index of the row nearest time t; it must lie within 1e-3 s (sim05's times are single-precision).
std::size_t row_at(const std::vector<double>& time, double t) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < time.size(); ++i)
    if (std::abs(time[i] - t) < std::abs(time[best] - t)) best = i;
  if (time.empty() || std::abs(time[best] - t) > 1e-3)
    throw std::runtime_error("no row at t = " + std::to_string(t));
  return best;
}

// Mass properties given in G&C body axes (x forward, y right, z down) into the body's grid axes, taken
// here as the CFD-style axes x aft, y up, z left (core/frames.hpp): J_grid = M J_gc M.
Mat3 inertia_from_gandc(double ixx, double iyy, double izz) {
  return cfd_to_gandc * Mat3::diagonal(ixx, iyy, izz) * cfd_to_gandc;
}

TrajectoryConfig nesc_case(int which) {
  const double slug_ft2 = constants::slug * foot * foot;
  TrajectoryConfig c;
  c.name = "nesc" + std::to_string(which);
  TrajectoryBody b;
  b.body.name = which == 1 ? "sphere" : "brick";
  if (which == 1) {
    b.body.main = {1.0 * constants::slug, inertia_from_gandc(3.6 * slug_ft2, 3.6 * slug_ft2, 3.6 * slug_ft2)};
  } else {
    b.body.main = {
        0.155404754 * constants::slug,
        inertia_from_gandc(0.001894220 * slug_ft2, 0.006211019 * slug_ft2, 0.007194665 * slug_ft2)};
    // p, q, r = 10, 20, 30 deg/s relative to inertial space, G&C body axes.
    b.omega = from_gandc(Vec3{10.0, 20.0, 30.0} * deg);
  }
  if (which == 3) {
    // Damping only: Clp = Cmq = Cnr = -1 with span b for roll and yaw and chord c for pitch. The table model
    // has one reference length L = b; the pitch damping moment q S c Cmq (q c / 2V) equals
    // q S b Cmq' (q b / 2V) with Cmq' = Cmq (c / b)^2.
    const double span = 0.33333 * foot, chord = 0.66667 * foot;
    b.loads = LoadSource::aero_table;
    b.aero_table.mach = {0.0};
    b.aero_table.alpha_total = {0.0};
    b.aero_table.coefficients = {{}};
    b.aero_table.damping_mach = {0.0};
    b.aero_table.damping = {{-1.0, -1.0 * (chord / span) * (chord / span), -1.0}};
    b.aero_reference = {0.22222 * foot * foot, span, {}};
  }
  c.bodies.push_back(b);
  c.atmosphere = {motion::AtmosphereModel::us1976, 30000.0 * foot};
  // Gravity: inverse square about the WGS-84 equatorial radius, scaled to the published local gravity at
  // release (see the head of this file).
  const double r_eq = 6378137.0, h0 = 30000.0 * foot, omega_earth = 7.2921150e-5;
  const double g_release = 32.10653699 * foot - omega_earth * omega_earth * (r_eq + h0);
  c.gravity.model = motion::GravityModel::inverse_square;
  c.gravity.planet_radius = r_eq;
  c.gravity.mu = g_release * (r_eq + h0) * (r_eq + h0);
  c.dt = 1e-3;
  c.end_time = 30.0;
  c.units = TelemetryUnits::imperial;
  return c;
}

struct Agreement {
  double altitude_ft = 0, down_velocity_ft_s = 0, attitude_deg = 0, euler_deg = 0;
};

// Runs the case and compares with one published simulation every second.
Agreement run_and_compare(int which, const std::string& reference) {
  const fs::path dir = fs::temp_directory_path() / ("ff_verify_nesc" + std::to_string(which));
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunContext ctx;
  ctx.output_dir = dir;
  const TrajectoryConfig cfg = nesc_case(which);
  const TrajectoryResult r = run_trajectory(cfg, ctx);
  EXPECT_EQ(r.stop_reason, "end time");
  const auto ours = read_csv(telemetry_file(dir, cfg.bodies[0].body.name));
  const auto ref = read_csv(reference_dir / reference);
  Agreement a;
  for (int s = 0; s <= 30; ++s) {
    const std::size_t i = row_at(ours.at("time_s"), s), k = row_at(ref.at("time"), s);
    a.altitude_ft =
        std::max(a.altitude_ft, std::abs(ours.at("altitude_ft")[i] - ref.at("altitudeMsl_ft")[k]));
    a.down_velocity_ft_s =
        std::max(a.down_velocity_ft_s, std::abs(ours.at("vz_ft_s")[i] - ref.at("feVelocity_ft_s_Z")[k]));
    const Euler321 eo{ours.at("yaw_deg")[i] * deg, ours.at("pitch_deg")[i] * deg,
                      ours.at("roll_deg")[i] * deg};
    const Euler321 er{ref.at("eulerAngle_deg_Yaw")[k] * deg, ref.at("eulerAngle_deg_Pitch")[k] * deg,
                      ref.at("eulerAngle_deg_Roll")[k] * deg};
    // Angle of the relative rotation R_ours^T R_ref: acos((tr - 1) / 2).
    const double tr = trace(transpose(to_matrix(eo)) * to_matrix(er));
    a.attitude_deg = std::max(a.attitude_deg, std::acos(std::clamp(0.5 * (tr - 1.0), -1.0, 1.0)) / deg);
    if (std::abs(er.pitch) < 80.0 * deg) {
      for (const double d : {eo.yaw - er.yaw, eo.pitch - er.pitch, eo.roll - er.roll})
        a.euler_deg = std::max(a.euler_deg, std::abs(std::remainder(d, 2.0 * constants::pi)) / deg);
    }
  }
  return a;
}

// The largest angle between the attitudes of two published simulations, at whole seconds.
double published_spread_deg(const std::string& a_file, const std::string& b_file) {
  const auto a = read_csv(reference_dir / a_file), b = read_csv(reference_dir / b_file);
  double spread = 0;
  for (int s = 0; s <= 30; ++s) {
    const std::size_t i = row_at(a.at("time"), s), k = row_at(b.at("time"), s);
    const Euler321 ea{a.at("eulerAngle_deg_Yaw")[i] * deg, a.at("eulerAngle_deg_Pitch")[i] * deg,
                      a.at("eulerAngle_deg_Roll")[i] * deg};
    const Euler321 eb{b.at("eulerAngle_deg_Yaw")[k] * deg, b.at("eulerAngle_deg_Pitch")[k] * deg,
                      b.at("eulerAngle_deg_Roll")[k] * deg};
    const double tr = trace(transpose(to_matrix(ea)) * to_matrix(eb));
    spread = std::max(spread, std::acos(std::clamp(0.5 * (tr - 1.0), -1.0, 1.0)) / deg);
  }
  return spread;
}

// attitude_allowance_deg: the 0.2 deg of Earth rotation and integration, plus, where the published
// simulations disagree with each other, their spread (a flat-Earth model cannot tell which is nearer).
void check(int which, const std::string& reference, double attitude_allowance_deg = 0.2) {
  const Agreement a = run_and_compare(which, reference);
  ::testing::Test::RecordProperty("altitude_ft", std::to_string(a.altitude_ft));
  ::testing::Test::RecordProperty("down_velocity_ft_s", std::to_string(a.down_velocity_ft_s));
  ::testing::Test::RecordProperty("attitude_deg", std::to_string(a.attitude_deg));
  std::printf(
      "NESC case %d vs %s: max |d altitude| %.4f ft, |d down velocity| %.5f ft/s, attitude %.4f deg, "
      "Euler angles %.4f deg (allowed %.3f deg)\n",
      which, reference.c_str(), a.altitude_ft, a.down_velocity_ft_s, a.attitude_deg, a.euler_deg,
      attitude_allowance_deg);
  // For `make verify`'s report (scripts/verify-report gathers report*.md of the build folders).
  std::ofstream report("report-nesc" + std::to_string(which) + ".md", std::ios::app);
  if (report.tellp() == 0)
    report << "### NESC check case " << which
           << "\n\n| reference | max d altitude (ft) | max d down velocity (ft/s) "
           << "| max attitude angle (deg) | allowed (deg) |\n|---|---|---|---|---|\n";
  report << fmt::format("| {} | {:.4f} | {:.5f} | {:.4f} | {:.3f} |\n", reference, a.altitude_ft,
                        a.down_velocity_ft_s, a.attitude_deg, attitude_allowance_deg);
  EXPECT_LE(a.altitude_ft, 0.5);
  EXPECT_LE(a.down_velocity_ft_s, 0.05);
  EXPECT_LE(a.attitude_deg, attitude_allowance_deg);
  EXPECT_LE(a.euler_deg, attitude_allowance_deg);
}

// The tumbling brick is sensitive to integration error: the two published simulations drift apart by
// 3.7 deg (case 2) and 0.66 deg (case 3) over 30 s. freeflight follows sim05 to the 0.2 deg above; against
// sim02 it must do no worse than sim05 does, plus that 0.2 deg.
void check_brick(int which, const std::string& stem) {
  const std::string sim02 = stem + "_sim02.csv", sim05 = stem + "_sim05_every0.1s.csv";
  const double spread = published_spread_deg(sim02, sim05);
  std::printf("NESC case %d: sim02 and sim05 differ by up to %.4f deg in attitude\n", which, spread);
  check(which, sim05);
  check(which, sim02, spread + 0.2);
}

}  // namespace

TEST(Nesc, Case1DroppedSphere) {
  fs::remove("report-nesc1.md");
  check(1, "Atmos_01_DroppedSphere_sim02.csv");
  check(1, "Atmos_01_DroppedSphere_sim05_every0.1s.csv");
}
TEST(Nesc, Case2TumblingBrickNoDamping) {
  fs::remove("report-nesc2.md");
  check_brick(2, "Atmos_02_TumblingBrickNoDamping");
}
TEST(Nesc, Case3TumblingBrickDamping) {
  fs::remove("report-nesc3.md");
  check_brick(3, "Atmos_03_TumblingBrickDamping");
}
