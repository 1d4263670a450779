#include "motion/rigid_body.hpp"

namespace freeflight::motion {

RigidBodyRate rigid_body_rate(const MassProperties& mp, const Mat3& inertia_inverse, const RigidBodyState& s,
                              const Loads& loads, const Vec3& gravity_acceleration) {
  // The stage quaternion is not unit (q + h k); the rotation uses its normalised value.
  const Quat q = normalized(s.attitude);
  const Vec3 moment_body = rotate_inverse(q, loads.moment);
  const Vec3 h = mp.inertia * s.omega;
  RigidBodyRate r;
  r.velocity = s.velocity;
  r.acceleration = loads.force / mp.mass + gravity_acceleration;
  r.attitude = quat_derivative(s.attitude, s.omega);
  r.omega = inertia_inverse * (moment_body - cross(s.omega, h));
  return r;
}

namespace {
RigidBodyState advance(const RigidBodyState& s, const RigidBodyRate& k, double h) {
  return {s.position + k.velocity * h, s.velocity + k.acceleration * h, s.attitude + k.attitude * h,
          s.omega + k.omega * h};
}
}  // namespace

RigidBodyState rk4_step(const MassProperties& mp, const RigidBodyState& s, const Loads& frozen_loads,
                        const GravityField& gravity, double dt) {
  const Mat3 jinv = inverse(mp.inertia);
  const auto rate = [&](const RigidBodyState& x) {
    return rigid_body_rate(mp, jinv, x, frozen_loads, gravity.acceleration(x.position));
  };
  const RigidBodyRate k1 = rate(s);
  const RigidBodyRate k2 = rate(advance(s, k1, 0.5 * dt));
  const RigidBodyRate k3 = rate(advance(s, k2, 0.5 * dt));
  const RigidBodyRate k4 = rate(advance(s, k3, dt));
  const double w = dt / 6.0;
  RigidBodyState out;
  out.position = s.position + (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity) * w;
  out.velocity =
      s.velocity + (k1.acceleration + 2.0 * k2.acceleration + 2.0 * k3.acceleration + k4.acceleration) * w;
  out.attitude =
      normalized(s.attitude + (k1.attitude + k2.attitude * 2.0 + k3.attitude * 2.0 + k4.attitude) * w);
  out.omega = s.omega + (k1.omega + 2.0 * k2.omega + 2.0 * k3.omega + k4.omega) * w;
  return out;
}

}  // namespace freeflight::motion
