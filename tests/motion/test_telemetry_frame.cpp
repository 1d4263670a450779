#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/frames.hpp"
#include "motion/aero_model.hpp"
#include "motion/telemetry_frame.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {

constexpr double deg = constants::deg;
// Angles and vectors here come from a few rotations of O(1) data: 1e-12 is thousands of ulps above
// round-off and far below any convention error (a sign or axis mix-up is O(1)).
constexpr double tol = 1e-12;

TelemetryReference reference() {
  TelemetryReference r;
  r.release_position_inertial = {3.0, -1.5, 0.8};
  r.release_altitude = 6000.0;
  r.area = 0.2;
  r.length = 0.5;
  return r;
}

TelemetryInput at_release(double speed = 240.0) {
  TelemetryInput in;
  in.time = 0.0;
  in.position_inertial = reference().release_position_inertial;
  in.air_velocity_inertial = {speed, 0.0, 0.0};
  in.air = us1976(6000.0);
  return in;
}

// The grid attitude (body -> inertial, CFD axes) of a body whose G&C axes have the Euler angles e
// relative to the G&C inertial axes.
Quat attitude_from_gandc_euler(const Euler321& e) {
  return Quat::from_matrix(cfd_to_gandc * to_matrix(e) * cfd_to_gandc);
}

}  // namespace

TEST(TelemetryFrame, AtReleaseEverythingIsZeroButTheFlightSpeed) {
  AngleUnwrapper roll;
  const TelemetrySample s = telemetry_sample(reference(), at_release(240.0), roll);
  EXPECT_EQ(norm(s.position), 0.0);
  EXPECT_EQ(s.yaw, 0.0);
  EXPECT_EQ(s.pitch, 0.0);
  EXPECT_EQ(s.roll, 0.0);
  EXPECT_NEAR(s.velocity_air_body.x, 240.0, tol * 240.0);  // u: flying forward through the air
  EXPECT_NEAR(s.velocity_air_body.y, 0.0, tol);
  EXPECT_NEAR(s.velocity_air_body.z, 0.0, tol);
  EXPECT_EQ(norm(s.velocity_inertial), 0.0);  // at rest relative to the carriage aircraft
  EXPECT_EQ(s.altitude, 6000.0);
  EXPECT_NEAR(s.mach, 240.0 / us1976(6000.0).speed_of_sound, 1e-15);
  EXPECT_NEAR(s.dynamic_pressure, 0.5 * us1976(6000.0).density * 240.0 * 240.0, 1e-10);
}

TEST(TelemetryFrame, NoseDown10DegReadsPitchMinus10) {
  TelemetryInput in = at_release();
  // Nose up is a rotation about G&C +y = CFD -z; nose down 10 deg is -10 deg about it.
  in.attitude = Quat::from_axis_angle({0.0, 0.0, -1.0}, -10 * deg);
  AngleUnwrapper roll;
  const TelemetrySample s = telemetry_sample(reference(), in, roll);
  EXPECT_NEAR(s.pitch, -10 * deg, tol);
  EXPECT_NEAR(s.yaw, 0.0, tol);
  EXPECT_NEAR(s.roll, 0.0, tol);
  // The horizontal wind now meets the body from above the nose: alpha = -10 deg.
  EXPECT_NEAR(s.alpha, -10 * deg, tol);
  EXPECT_NEAR(s.alpha_total, 10 * deg, tol);
}

TEST(TelemetryFrame, NoseRightIsPositiveYawAndRightWingDownIsPositiveRoll) {
  AngleUnwrapper r1, r2;
  TelemetryInput in = at_release();
  // Nose right: about G&C +z (down) = CFD -y.
  in.attitude = Quat::from_axis_angle({0.0, -1.0, 0.0}, 20 * deg);
  const TelemetrySample a = telemetry_sample(reference(), in, r1);
  EXPECT_NEAR(a.yaw, 20 * deg, tol);
  EXPECT_NEAR(a.pitch, 0.0, tol);
  EXPECT_NEAR(a.beta, -20 * deg, tol);  // the wind now comes from the left of the nose
  // Right wing down: about G&C +x (forward) = CFD -x.
  in.attitude = Quat::from_axis_angle({-1.0, 0.0, 0.0}, 30 * deg);
  const TelemetrySample b = telemetry_sample(reference(), in, r2);
  EXPECT_NEAR(b.roll, 30 * deg, tol);
  EXPECT_NEAR(b.yaw, 0.0, tol);
}

TEST(TelemetryFrame, RecoversArbitraryEulerAngles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-170.0, 170.0), v(-80.0, 80.0);
  for (int n = 0; n < 100; ++n) {
    const Euler321 e{u(rng) * deg, v(rng) * deg, u(rng) * deg};
    TelemetryInput in = at_release();
    in.attitude = attitude_from_gandc_euler(e);
    AngleUnwrapper roll;
    const TelemetrySample s = telemetry_sample(reference(), in, roll);
    EXPECT_NEAR(s.yaw, e.yaw, 1e-10);  // 1e-10: the asin/atan2 inversion loses a few digits near |pitch| 80
    EXPECT_NEAR(s.pitch, e.pitch, 1e-10);
    EXPECT_NEAR(s.roll, e.roll, 1e-10);
  }
}

TEST(TelemetryFrame, RollIsUnwrappedThroughSeveralTurns) {
  // Rolling right at a steady 10 deg per sample through 3.5 turns, pitched 5 deg nose up and yawed 3 deg.
  TelemetryFrame frame(reference());
  TelemetrySample s;
  for (int k = 0; k <= 126; ++k) {
    TelemetryInput in = at_release();
    in.time = 0.01 * k;
    in.attitude = attitude_from_gandc_euler({3 * deg, 5 * deg, 10.0 * k * deg});
    s = frame.sample(in);
    EXPECT_NEAR(s.roll, 10.0 * k * deg, 1e-10);
  }
  EXPECT_NEAR(s.roll / deg, 1260.0, 1e-8);
  EXPECT_NEAR(frame.last_roll() / deg, 1260.0, 1e-8);
  // Rolling back left through zero goes negative.
  TelemetryFrame back(reference());
  for (int k = 0; k <= 80; ++k) {
    TelemetryInput in = at_release();
    in.attitude = attitude_from_gandc_euler({0.0, 0.0, -9.0 * k * deg});
    s = back.sample(in);
  }
  EXPECT_NEAR(s.roll / deg, -720.0, 1e-8);
  // A restart resumes the count.
  TelemetryFrame resumed(reference());
  resumed.resume(1260.0 * deg);
  TelemetryInput in = at_release();
  in.attitude = attitude_from_gandc_euler({0.0, 0.0, 190.0 * deg});
  EXPECT_NEAR(resumed.sample(in).roll / deg, 1270.0, 1e-8);
}

TEST(TelemetryFrame, PositionVelocityAndAltitudeInGandcAxes) {
  TelemetryInput in = at_release(200.0);
  // 100 m below, 20 m downstream (aft) and 5 m out of the left wing since release, falling at 50 m/s.
  in.position_inertial = reference().release_position_inertial + Vec3{20.0, -100.0, 5.0};
  in.velocity_inertial = {0.0, -50.0, 0.0};
  AngleUnwrapper roll;
  const TelemetrySample s = telemetry_sample(reference(), in, roll);
  EXPECT_NEAR(s.position.x, -20.0, tol * 100);  // forward is upstream
  EXPECT_NEAR(s.position.y, -5.0, tol * 100);   // left of the release point
  EXPECT_NEAR(s.position.z, 100.0, tol * 100);  // down
  EXPECT_NEAR(s.altitude, 5900.0, tol * 6000);
  EXPECT_NEAR(s.velocity_inertial.z, 50.0, tol * 100);  // falling: down is +z
  EXPECT_NEAR(s.velocity_air_body.x, 200.0, tol * 200);
  EXPECT_NEAR(s.velocity_air_body.z, 50.0, tol * 200);  // wind from below
  EXPECT_NEAR(s.alpha, std::atan2(50.0, 200.0), tol);
}

TEST(TelemetryFrame, RatesForcesMomentsAndCoefficientsInBodyAxes) {
  TelemetryInput in = at_release(250.0);
  in.omega_body = {0.1, -0.2, -0.3};           // grid axes: -x aft = roll, -z = pitch, -y = yaw in G&C
  in.force_inertial = {-100.0, 2000.0, 50.0};  // thrust-like forward, up, to the left
  in.moment_inertial = {0.0, 0.0, 300.0};      // about CFD +z: nose-down pitch for an aligned body
  AngleUnwrapper roll;
  const TelemetryReference ref = reference();
  const TelemetrySample s = telemetry_sample(ref, in, roll);
  EXPECT_NEAR(s.rates.x, -0.1, tol);
  EXPECT_NEAR(s.rates.y, 0.3, tol);
  EXPECT_NEAR(s.rates.z, 0.2, tol);
  EXPECT_NEAR(s.force.x, 100.0, tol * 2000);
  EXPECT_NEAR(s.force.y, -50.0, tol * 2000);
  EXPECT_NEAR(s.force.z, -2000.0, tol * 2000);
  EXPECT_NEAR(s.moment.y, -300.0, tol * 300);
  const double qs = s.dynamic_pressure * ref.area;
  EXPECT_NEAR(s.force_coefficient.z, -2000.0 / qs, 1e-14);
  EXPECT_NEAR(s.moment_coefficient.y, -300.0 / (qs * ref.length), 1e-14);
  // No air speed, no dynamic pressure: coefficients are reported as 0, not inf or NaN.
  in.air_velocity_inertial = {};
  const TelemetrySample still = telemetry_sample(ref, in, roll);
  EXPECT_EQ(still.dynamic_pressure, 0.0);
  EXPECT_EQ(norm(still.force_coefficient), 0.0);
  EXPECT_EQ(still.alpha, 0.0);
}

TEST(TelemetryFrame, AgreesWithTheAeroModelOnAirDataAndLoads) {
  AeroTable t;
  t.mach = {0.3, 1.2};
  t.alpha_total = {0.0, 40 * deg};
  t.coefficients = {{0.3, 0.0, 0, 0, 0.0, 0},
                    {0.4, 1.5, 0, 0, -1.0, 0},
                    {0.5, 0.0, 0, 0, 0.0, 0},
                    {0.6, 1.8, 0, 0, -1.3, 0}};
  TelemetryInput in = at_release(230.0);
  in.attitude = attitude_from_gandc_euler({7 * deg, 12 * deg, 40 * deg});
  in.velocity_inertial = {5.0, -30.0, 2.0};
  in.omega_body = {0.2, 0.1, -0.4};
  const AeroReference aref{0.2, 0.5, {-1.0, 0.0, 0.0}};
  const AeroLoads l = aero_loads(
      t, aref,
      {in.attitude, in.velocity_inertial, in.omega_body, {-1.0, 0.0, 0.0}, in.air_velocity_inertial, in.air});
  in.force_inertial = l.force_inertial;
  in.moment_inertial = l.moment_inertial;
  AngleUnwrapper roll;
  const TelemetrySample s = telemetry_sample(reference(), in, roll);
  EXPECT_NEAR(s.mach, l.mach, 1e-14);
  EXPECT_NEAR(s.alpha, l.alpha, tol);
  EXPECT_NEAR(s.beta, l.beta, tol);
  EXPECT_NEAR(s.alpha_total, l.alpha_total, tol);
  EXPECT_NEAR(norm(s.force - l.force_gandc), 0.0, 1e-9 * norm(l.force_gandc));
  EXPECT_NEAR(norm(s.moment - l.moment_gandc), 0.0, 1e-9 * norm(l.moment_gandc));
  EXPECT_NEAR(norm(s.velocity_air_body - l.air_velocity_gandc), 0.0, 1e-12 * 230);
}
