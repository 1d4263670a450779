#pragma once
// One telemetry record of a body (issue 4 item 7; DESIGN.md "G&C telemetry frame"), in SI and radians;
// coupling/telemetry_writer.hpp turns it into a CSV row in the chosen units.
//
// Frames. Positions are in the G&C inertial frame (x forward = upstream, y right, z down; core/frames.hpp)
// with the origin at the body's CG at release. Yaw, pitch, roll are the 3-2-1 Euler angles of the body's
// G&C axes relative to the G&C inertial axes, so a store whose grid axes are aligned with the CFD axes
// reads 0, 0, 0, and one pitched nose-down by 10 deg reads pitch -10 deg. Roll is unwrapped (cumulative
// over turns); yaw is in (-180, 180] deg. Velocities u v w are the body's velocity relative to the air
// mass, in G&C body axes, the one that sets Mach, alpha and beta: u ~ the flight speed at release. The
// velocity relative to the inertial frame (the carriage aircraft) is kept too, in G&C inertial axes. p q r
// are the body rates relative to the inertial frame in G&C body axes. Forces and moments (about the CG)
// are the external loads of the load source (gravity excluded) in G&C body axes, and their coefficients
// C = F/(q S), C_M = M/(q S L); the coefficients are 0 when q = 0 (at rest in the air, or in vacuum).

#include "core/angle_unwrap.hpp"
#include "core/quat.hpp"
#include "core/vec3.hpp"
#include "motion/atmosphere.hpp"

namespace freeflight::motion {

struct TelemetrySample {
  double time = 0.0;                          // s
  Vec3 position{};                            // m, G&C inertial, from the release CG
  double yaw = 0.0, pitch = 0.0, roll = 0.0;  // rad; roll unwrapped
  Vec3 velocity_air_body{};                   // m/s, (u, v, w): relative to the air, G&C body axes
  Vec3 velocity_inertial{};                   // m/s, relative to the inertial frame, G&C inertial axes
  Vec3 rates{};                               // rad/s, (p, q, r), G&C body axes
  double mach = 0.0;
  double altitude = 0.0;                              // m, geometric
  double dynamic_pressure = 0.0;                      // Pa
  double alpha = 0.0, beta = 0.0, alpha_total = 0.0;  // rad
  Vec3 force{};                                       // N, G&C body axes
  Vec3 moment{};                                      // N m, about the CG, G&C body axes
  Vec3 force_coefficient{};                           // CX, CY, CZ (body axes)
  Vec3 moment_coefficient{};                          // Cl, Cm, Cn (body axes)
};

// What stays fixed over a run.
struct TelemetryReference {
  Vec3 release_position_inertial{};  // m, the CG at release, inertial (CFD) axes
  double release_altitude = 0.0;     // m, geometric altitude of that CG
  double area = 1.0;                 // m^2, reference area of the coefficients
  double length = 1.0;               // m, reference length of the moment coefficients
};

// The body's state and loads at one instant, all in inertial (CFD) axes except where said.
struct TelemetryInput {
  double time = 0.0;
  Vec3 position_inertial{};      // m, CG
  Vec3 velocity_inertial{};      // m/s, CG
  Quat attitude;                 // body (grid axes) -> inertial
  Vec3 omega_body{};             // rad/s, body grid axes
  Vec3 force_inertial{};         // N, external loads without gravity
  Vec3 moment_inertial{};        // N m, about the CG
  Vec3 air_velocity_inertial{};  // m/s, the free stream
  AtmosphereState air;           // at the current altitude
};

// Altitude = release altitude + (y - y at release) (DESIGN.md "Conventions").
inline double telemetry_altitude(const TelemetryReference& ref, const Vec3& position_inertial) {
  return ref.release_altitude + (position_inertial.y - ref.release_position_inertial.y);
}

// One sample; `roll_unwrapper` carries the cumulative roll from the previous sample.
TelemetrySample telemetry_sample(const TelemetryReference& ref, const TelemetryInput& in,
                                 AngleUnwrapper& roll_unwrapper);

// The per-body telemetry state over a run: the reference and the roll unwrapper.
class TelemetryFrame {
 public:
  TelemetryFrame() = default;
  explicit TelemetryFrame(const TelemetryReference& ref) : m_ref(ref) {}
  TelemetrySample sample(const TelemetryInput& in) { return telemetry_sample(m_ref, in, m_roll); }
  const TelemetryReference& reference() const { return m_ref; }
  // The unwrapped roll of the last sample, for checkpoints; `resume` continues from it on restart.
  double last_roll() const { return m_roll.value(); }
  void resume(double last_roll_unwrapped) { m_roll.reset(last_roll_unwrapped); }

 private:
  TelemetryReference m_ref;
  AngleUnwrapper m_roll;
};

}  // namespace freeflight::motion
