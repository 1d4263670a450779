#include "motion/telemetry_frame.hpp"

#include <algorithm>
#include <cmath>

#include "core/euler.hpp"
#include "core/frames.hpp"

namespace freeflight::motion {

TelemetrySample telemetry_sample(const TelemetryReference& ref, const TelemetryInput& in,
                                 AngleUnwrapper& roll_unwrapper) {
  TelemetrySample s;
  s.time = in.time;
  s.position = to_gandc(in.position_inertial - ref.release_position_inertial);
  s.altitude = telemetry_altitude(ref, in.position_inertial);

  // The body's G&C axes in the G&C inertial axes: R_gc = M R M with M = cfd_to_gandc (its own inverse).
  const Mat3 r_gc = cfd_to_gandc * to_matrix(in.attitude) * cfd_to_gandc;
  const Euler321 e = euler321_from_matrix(r_gc);
  s.yaw = e.yaw;
  s.pitch = e.pitch;
  s.roll = roll_unwrapper(e.roll);

  const auto to_body_gandc = [&](const Vec3& v_inertial) {
    return to_gandc(rotate_inverse(in.attitude, v_inertial));
  };
  s.velocity_inertial = to_gandc(in.velocity_inertial);
  s.velocity_air_body = to_body_gandc(in.velocity_inertial - in.air_velocity_inertial);
  s.rates = to_gandc(in.omega_body);

  const Vec3& vb = s.velocity_air_body;
  const double speed = norm(vb);
  s.mach = speed / in.air.speed_of_sound;
  s.dynamic_pressure = 0.5 * in.air.density * speed * speed;
  if (speed > 0.0) {
    s.alpha = std::atan2(vb.z, vb.x);
    s.beta = std::asin(std::clamp(vb.y / speed, -1.0, 1.0));
    s.alpha_total = std::atan2(std::hypot(vb.y, vb.z), vb.x);
  }

  s.force = to_body_gandc(in.force_inertial);
  s.moment = to_body_gandc(in.moment_inertial);
  const double qs = s.dynamic_pressure * ref.area;
  if (qs > 0.0) {
    s.force_coefficient = s.force / qs;
    s.moment_coefficient = s.moment / (qs * ref.length);
  }
  return s;
}

}  // namespace freeflight::motion
