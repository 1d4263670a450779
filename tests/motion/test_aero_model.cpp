#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"
#include "core/frames.hpp"
#include "motion/aero_model.hpp"
#include "motion/atmosphere.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {

constexpr double deg = constants::deg;

// Coefficients that are bilinear in (Mach, alpha_t), so that bilinear interpolation must reproduce them
// exactly inside the table.
AeroCoefficients bilinear_coefficients(double m, double a) {
  return {0.3 + 0.1 * m - 0.05 * a + 0.02 * m * a,
          0.1 + 2.0 * a + 0.5 * m * a,
          0.01 * m + 0.03 * a,
          0.002 * m * a,
          -0.05 - 1.5 * a - 0.1 * m * a,
          -0.02 * a + 0.01 * m};
}

AeroTable bilinear_table() {
  AeroTable t;
  t.mach = {0.2, 0.6, 0.9, 1.2, 2.0};
  t.alpha_total = {0.0, 2 * deg, 5 * deg, 10 * deg, 20 * deg, 45 * deg, 90 * deg, 180 * deg};
  for (double m : t.mach)
    for (double a : t.alpha_total) t.coefficients.push_back(bilinear_coefficients(m, a));
  t.damping_mach = {0.5, 1.5};
  t.damping = {{-0.1, -20.0, -18.0}, {-0.3, -10.0, -8.0}};
  return t;
}

// A body of revolution: CY = Cl = Cn = 0, CN and Cm odd-like in alpha_t, no damping.
AeroTable axisymmetric_table() {
  AeroTable t;
  t.mach = {0.5, 1.0};
  t.alpha_total = {0.0, 10 * deg, 30 * deg};
  for (double m : t.mach)
    for (double a : t.alpha_total)
      t.coefficients.push_back({0.2 + 0.1 * m, 3.0 * a, 0.0, 0.0, -1.2 * a - 0.2 * m * a, 0.0});
  return t;
}

AeroInput base_input(double speed = 250.0) {
  AeroInput in;
  in.air = us1976(3000.0);
  // The aircraft at rest in I, the air moving downstream (+x) at the flight speed (DESIGN.md).
  in.air_velocity_inertial = {speed, 0.0, 0.0};
  in.cg_velocity_inertial = {};
  in.cg_body = {-2.0, 0.0, 0.0};  // grid axes: nose at the origin, x aft
  return in;
}

AeroReference reference_at_cg(const AeroInput& in) { return {0.1, 0.4, in.cg_body}; }

// The G&C body axes: y right. In CFD / grid axes that is -z, so a nose-up pitch theta is a rotation by
// theta about -z of the grid axes (which start aligned with I: nose upstream, -x).
Quat pitch_up(double theta) { return Quat::from_axis_angle({0.0, 0.0, -1.0}, theta); }
// Roll about the body's own forward axis (grid -x), right wing down for positive phi.
Quat roll_body(double phi) { return Quat::from_axis_angle({-1.0, 0.0, 0.0}, phi); }

// Loads here are a few dozen flops from O(1e5) values; 1e-9 relative of the load scale is far above
// round-off (1e-16 x ~100 ops) and far below any sign or axis error (O(1)).
void expect_vec_near(const Vec3& a, const Vec3& b, double scale, const char* what) {
  const double tol = 1e-9 * scale;
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

}  // namespace

TEST(AeroTable, BilinearDataInterpolatedExactly) {
  const AeroTable t = bilinear_table();
  validate(t);
  // Inside every cell, on breakpoints and on cell edges. Bilinear data is reproduced to round-off:
  // 1e-13 on coefficients of O(1) allows a few hundred ulps.
  for (double m : {0.2, 0.35, 0.6, 0.77, 1.0, 1.2, 1.999, 2.0})
    for (double a : {0.0, 1 * deg, 2 * deg, 7.5 * deg, 33 * deg, 90 * deg, 120 * deg, 180 * deg}) {
      const AeroCoefficients c = interpolate(t, m, a), e = bilinear_coefficients(m, a);
      EXPECT_NEAR(c.CA, e.CA, 1e-13);
      EXPECT_NEAR(c.CN, e.CN, 1e-13);
      EXPECT_NEAR(c.CY, e.CY, 1e-13);
      EXPECT_NEAR(c.Cl, e.Cl, 1e-13);
      EXPECT_NEAR(c.Cm, e.Cm, 1e-13);
      EXPECT_NEAR(c.Cn, e.Cn, 1e-13);
    }
}

TEST(AeroTable, NonlinearDataIsPiecewiseBilinearNotExact) {
  // CN = alpha^2 between breakpoints 0 and 10 deg: interpolation gives the chord, above the curve.
  AeroTable t;
  t.mach = {1.0};
  t.alpha_total = {0.0, 10 * deg};
  t.coefficients = {{0, 0, 0, 0, 0, 0}, {0, 100 * deg * deg, 0, 0, 0, 0}};
  const double a = 5 * deg;
  EXPECT_NEAR(interpolate(t, 1.0, a).CN, 50 * deg * deg, 1e-15);
  EXPECT_GT(interpolate(t, 1.0, a).CN, 25 * deg * deg);  // the true alpha^2, below the chord
}

TEST(AeroTable, ClampsAtTableEdges) {
  const AeroTable t = bilinear_table();
  // Beyond the last Mach the edge values hold, in each direction separately (no extrapolation).
  const AeroCoefficients above = interpolate(t, 3.5, 7.5 * deg), edge = interpolate(t, 2.0, 7.5 * deg);
  EXPECT_EQ(above.CN, edge.CN);
  EXPECT_EQ(above.Cm, edge.Cm);
  const AeroCoefficients below = interpolate(t, 0.05, 7.5 * deg), low = interpolate(t, 0.2, 7.5 * deg);
  EXPECT_EQ(below.CA, low.CA);
  EXPECT_NE(below.CA, bilinear_coefficients(0.05, 7.5 * deg).CA);  // the bilinear law would differ
  // A table ending at 20 deg clamps alpha_t beyond it.
  AeroTable s = axisymmetric_table();
  EXPECT_EQ(interpolate(s, 0.7, 60 * deg).CN, interpolate(s, 0.7, 30 * deg).CN);
  // Damping clamps too.
  EXPECT_EQ(interpolate_damping(t, 0.1).Cmq, -20.0);
  EXPECT_EQ(interpolate_damping(t, 3.0).Cmq, -10.0);
  EXPECT_NEAR(interpolate_damping(t, 1.0).Cmq, -15.0, 1e-13);
}

TEST(AeroTable, SingleBreakpointTablesAreConstantInThatDirection) {
  AeroTable t;
  t.mach = {0.8};
  t.alpha_total = {0.0, 10 * deg};
  t.coefficients = {{0.3, 0.0, 0, 0, 0.0, 0}, {0.3, 0.5, 0, 0, -0.4, 0}};
  validate(t);
  EXPECT_NEAR(interpolate(t, 0.2, 5 * deg).CN, 0.25, 1e-15);
  EXPECT_NEAR(interpolate(t, 1.7, 5 * deg).Cm, -0.2, 1e-15);
}

TEST(AeroTable, ValidateRejectsBadTables) {
  AeroTable t = bilinear_table();
  t.mach[2] = t.mach[1];
  EXPECT_THROW(validate(t), std::invalid_argument);
  t = bilinear_table();
  t.coefficients.pop_back();
  EXPECT_THROW(validate(t), std::invalid_argument);
  t = bilinear_table();
  t.damping.pop_back();
  EXPECT_THROW(validate(t), std::invalid_argument);
  t = bilinear_table();
  t.coefficients[3].Cm = std::nan("");
  EXPECT_THROW(validate(t), std::invalid_argument);
  t = AeroTable{};
  EXPECT_THROW(validate(t), std::invalid_argument);
}

TEST(AeroLoads, AirDataFromRelativeWind) {
  const AeroTable t = axisymmetric_table();
  AeroInput in = base_input(250.0);
  in.attitude = pitch_up(7 * deg);
  const AeroLoads l = aero_loads(t, reference_at_cg(in), in);
  EXPECT_NEAR(l.airspeed, 250.0, 1e-12);
  EXPECT_NEAR(l.mach, 250.0 / in.air.speed_of_sound, 1e-15);
  EXPECT_NEAR(l.dynamic_pressure, 0.5 * in.air.density * 250.0 * 250.0, 1e-9);
  // Nose up 7 deg in a horizontal wind: alpha = alpha_t = 7 deg, no sideslip; 1e-14 rad is round-off.
  EXPECT_NEAR(l.alpha, 7 * deg, 1e-14);
  EXPECT_NEAR(l.alpha_total, 7 * deg, 1e-14);
  EXPECT_NEAR(l.beta, 0.0, 1e-14);
  EXPECT_NEAR(l.aero_roll, 0.0, 1e-14);
  EXPECT_GT(l.air_velocity_gandc.x, 0.0);  // u > 0: flying forward
  EXPECT_GT(l.air_velocity_gandc.z, 0.0);  // w > 0: the wind comes from below the nose
}

TEST(AeroLoads, PurePitchGivesNormalForceAndPitchMomentInPitchPlaneOnly) {
  const AeroTable t = axisymmetric_table();
  AeroInput in = base_input();
  const double theta = 8 * deg;
  in.attitude = pitch_up(theta);
  const AeroReference ref = reference_at_cg(in);
  const AeroLoads l = aero_loads(t, ref, in);
  const AeroCoefficients c = interpolate(t, l.mach, l.alpha_total);
  const double qs = l.dynamic_pressure * ref.area, qsl = qs * ref.length;
  ASSERT_GT(c.CN, 0.0);
  ASSERT_LT(c.Cm, 0.0);
  expect_vec_near(l.force_gandc, {-c.CA * qs, 0.0, -c.CN * qs}, qs, "force, G&C body");
  expect_vec_near(l.moment_gandc, {0.0, c.Cm * qsl, 0.0}, qsl, "moment, G&C body");
  // In the inertial frame: the body's up axis is tilted back by theta, so the normal force gives lift
  // (+y) and a downstream (+x) part; axial force pushes along the body axis, i.e. downstream and down.
  const Vec3 up_body{std::sin(theta), std::cos(theta), 0.0}, nose{-std::cos(theta), std::sin(theta), 0.0};
  expect_vec_near(l.force_inertial, c.CN * qs * up_body - c.CA * qs * nose, qs, "force, inertial");
  // Cm < 0 pitches the nose down: about +z of I (the nose-up rotation was about -z).
  expect_vec_near(l.moment_inertial, {0.0, 0.0, -c.Cm * qsl}, qsl, "moment, inertial");
  EXPECT_GT(l.force_inertial.y, 0.0);
  EXPECT_GT(l.moment_inertial.z, 0.0);
}

TEST(AeroLoads, RollingTheBody90DegMovesTheSameLoadsIntoTheYawPlane) {
  const AeroTable t = axisymmetric_table();
  AeroInput in = base_input();
  in.attitude = pitch_up(8 * deg);
  const AeroReference ref = reference_at_cg(in);
  const AeroLoads pitch = aero_loads(t, ref, in);
  in.attitude = pitch_up(8 * deg) * roll_body(90 * deg);  // right wing down: the crossflow now from the right
  const AeroLoads yaw = aero_loads(t, ref, in);
  const double qs = pitch.dynamic_pressure * ref.area, qsl = qs * ref.length;
  EXPECT_NEAR(yaw.alpha_total, pitch.alpha_total, 1e-14);
  EXPECT_NEAR(yaw.aero_roll, 90 * deg, 1e-14);
  EXPECT_NEAR(yaw.beta, 8 * deg, 1e-14);  // wind from the right: positive sideslip
  EXPECT_NEAR(yaw.alpha, 0.0, 1e-14);
  // Normal force now along -y (to the left), the pitch moment now a yaw moment -Cm about z.
  expect_vec_near(yaw.force_gandc, {pitch.force_gandc.x, pitch.force_gandc.z, 0.0}, qs, "force, G&C");
  expect_vec_near(yaw.moment_gandc, {0.0, 0.0, -pitch.moment_gandc.y}, qsl, "moment, G&C");
  EXPECT_GT(yaw.moment_gandc.z, 0.0);  // stable: nose turns right, into the wind from the right
  // A body of revolution feels the same loads in space whatever its roll.
  for (double phi : {90 * deg, 33 * deg, -140 * deg, 270 * deg}) {
    in.attitude = pitch_up(8 * deg) * roll_body(phi);
    const AeroLoads r = aero_loads(t, ref, in);
    expect_vec_near(r.force_inertial, pitch.force_inertial, qs, "force, inertial, rolled");
    expect_vec_near(r.moment_inertial, pitch.moment_inertial, qsl, "moment, inertial, rolled");
  }
}

TEST(AeroLoads, SideForceAndRollYawCoefficientsFollowAeroballisticAxes) {
  // CY along y' and Cn about z' of the aeroballistic axes: at phi_a = 0 they are body y and z; at
  // phi_a = 90 deg, y' = -z and z' = +y.
  AeroTable t;
  t.mach = {0.1, 3.0};
  t.alpha_total = {0.0, 60 * deg};
  for (int i = 0; i < 4; ++i) t.coefficients.push_back({0.0, 0.0, 0.2, 0.01, 0.0, 0.03});
  AeroInput in = base_input();
  const AeroReference ref = reference_at_cg(in);
  in.attitude = pitch_up(5 * deg);
  const AeroLoads a = aero_loads(t, ref, in);
  const double qs = a.dynamic_pressure * ref.area, qsl = qs * ref.length;
  expect_vec_near(a.force_gandc, {0.0, 0.2 * qs, 0.0}, qs, "CY at phi_a = 0");
  expect_vec_near(a.moment_gandc, {0.01 * qsl, 0.0, 0.03 * qsl}, qsl, "Cl, Cn at phi_a = 0");
  in.attitude = pitch_up(5 * deg) * roll_body(90 * deg);
  const AeroLoads b = aero_loads(t, ref, in);
  expect_vec_near(b.force_gandc, {0.0, 0.0, -0.2 * qs}, qs, "CY at phi_a = 90");
  expect_vec_near(b.moment_gandc, {0.01 * qsl, 0.03 * qsl, 0.0}, qsl, "Cl, Cn at phi_a = 90");
}

TEST(AeroLoads, MomentTransferFromReferencePointToCg) {
  const AeroTable t = axisymmetric_table();
  AeroInput in = base_input();
  in.attitude = pitch_up(6 * deg);
  AeroReference ref = reference_at_cg(in);
  const AeroLoads at_cg = aero_loads(t, ref, in);
  // Reference point d ahead of the CG (the nose is -x in grid axes): the normal force acting there,
  // upward, adds a nose-up moment d CN q S, so Cm about the CG = Cm_ref + CN d / L.
  const double d = 0.3;
  ref.moment_reference_body = in.cg_body + Vec3{-d, 0.0, 0.0};
  const AeroLoads moved = aero_loads(t, ref, in);
  const AeroCoefficients c = interpolate(t, at_cg.mach, at_cg.alpha_total);
  const double qs = at_cg.dynamic_pressure * ref.area, qsl = qs * ref.length;
  expect_vec_near(moved.force_gandc, at_cg.force_gandc, qs, "force unchanged");
  EXPECT_NEAR(moved.moment_gandc.y / qsl, c.Cm + c.CN * d / ref.length, 1e-12);
  EXPECT_NEAR(moved.moment_gandc.x, 0.0, 1e-9 * qsl);
  EXPECT_NEAR(moved.moment_gandc.z, 0.0, 1e-9 * qsl);
  // A reference point h below the CG (G&C z down): the axial force F = -CA q S x acting there gives
  // r x F = h z x (-CA q S x) = -h CA q S y, nose down, so Cm about the CG = Cm_ref - CA h / L (the normal
  // force along z has no arm).
  const double h = 0.05;
  ref.moment_reference_body = in.cg_body + from_gandc(Vec3{0.0, 0.0, h});
  const AeroLoads below = aero_loads(t, ref, in);
  const double expected = c.Cm - c.CA * h / ref.length;
  EXPECT_NEAR(below.moment_gandc.y / qsl, expected, 1e-12);
}

TEST(AeroLoads, DampingOpposesRotation) {
  AeroTable t = axisymmetric_table();
  t.damping_mach = {0.1, 3.0};
  t.damping = {{-0.5, -30.0, -25.0}, {-0.5, -30.0, -25.0}};
  AeroInput in = base_input(200.0);
  const AeroReference ref = reference_at_cg(in);
  const AeroLoads still = aero_loads(t, ref, in);
  const Vec3 rates_gc{2.0, 0.5, -0.3};  // p q r, rad/s
  in.omega_body = from_gandc(rates_gc);
  const AeroLoads spinning = aero_loads(t, ref, in);
  const double qsl = still.dynamic_pressure * ref.area * ref.length;
  const double k = ref.length / (2.0 * 200.0);  // p L / (2V)
  const Vec3 extra = spinning.moment_gandc - still.moment_gandc;
  expect_vec_near(extra, {-0.5 * k * 2.0 * qsl, -30.0 * k * 0.5 * qsl, -25.0 * k * -0.3 * qsl}, qsl,
                  "damping moment");
  EXPECT_LT(dot(extra, rates_gc), 0.0);
  expect_vec_near(spinning.force_gandc, still.force_gandc, qsl, "damping adds no force");
}

TEST(AeroLoads, OnlyTheWindRelativeToTheAirMassMatters) {
  const AeroTable t = axisymmetric_table();
  AeroInput in = base_input(230.0);
  in.attitude = pitch_up(4 * deg) * roll_body(20 * deg);
  in.cg_velocity_inertial = {10.0, -35.0, 3.0};
  const AeroReference ref = reference_at_cg(in);
  const AeroLoads a = aero_loads(t, ref, in);
  const Vec3 shift{-55.0, 12.0, 7.0};
  in.cg_velocity_inertial += shift;
  in.air_velocity_inertial += shift;
  const AeroLoads b = aero_loads(t, ref, in);
  const double qs = a.dynamic_pressure * ref.area;
  EXPECT_NEAR(b.mach, a.mach, 1e-14);
  expect_vec_near(b.force_inertial, a.force_inertial, qs, "force");
  expect_vec_near(b.moment_inertial, a.moment_inertial, qs * ref.length, "moment");
  // Moving with the air: no wind, no loads.
  in.cg_velocity_inertial = in.air_velocity_inertial;
  const AeroLoads c = aero_loads(t, ref, in);
  EXPECT_EQ(c.dynamic_pressure, 0.0);
  EXPECT_EQ(norm(c.force_inertial), 0.0);
  EXPECT_EQ(norm(c.moment_inertial), 0.0);
}

TEST(AeroLoads, FallingStoreSeesWindFromBelow) {
  // A store falling at 50 m/s, level, in a 200 m/s free stream: the wind comes from below, alpha > 0,
  // alpha = atan(50/200).
  const AeroTable t = axisymmetric_table();
  AeroInput in = base_input(200.0);
  in.cg_velocity_inertial = {0.0, -50.0, 0.0};
  const AeroLoads l = aero_loads(t, reference_at_cg(in), in);
  EXPECT_NEAR(l.alpha, std::atan2(50.0, 200.0), 1e-14);
  EXPECT_NEAR(l.beta, 0.0, 1e-14);
  EXPECT_GT(l.force_inertial.y, 0.0);  // the normal force resists the fall
}

TEST(AeroLoads, FlyingBackwardGivesTotalAngleAbove90Deg) {
  const AeroTable t = bilinear_table();
  AeroInput in = base_input(100.0);
  in.attitude = pitch_up(150 * deg);
  const AeroLoads l = aero_loads(t, reference_at_cg(in), in);
  EXPECT_NEAR(l.alpha_total, 150 * deg, 1e-13);
  EXPECT_GT(l.air_velocity_gandc.x, -100.0 - 1e-9);
  EXPECT_LT(l.air_velocity_gandc.x, 0.0);
}
