#pragma once
// One free rigid body (DESIGN.md "(6+)DOF"; thesis eq. 43-48): state, loads, Newton-Euler equations with
// quaternion kinematics, and the classical RK4 step of thesis eq. 51-52 with the external (aerodynamic)
// loads frozen over the step and gravity re-evaluated at every stage. Hinged components are in
// motion/multibody.hpp, which reduces to this for a body without components.

#include "core/quat.hpp"
#include "core/vec3.hpp"
#include "motion/gravity_field.hpp"
#include "motion/mass_properties.hpp"

namespace freeflight::motion {

// Plain data: checkpointed bit for bit (motion/state_io.hpp).
struct RigidBodyState {
  Vec3 position;  // CG in the inertial frame I, m
  Vec3 velocity;  // CG velocity in I, m/s
  Quat attitude;  // body -> I, unit
  Vec3 omega;     // angular velocity of the body relative to I, in body axes, rad/s
};

// External loads on one body, gravity excluded: force in inertial axes, moment about the body's CG in
// inertial axes (the loads interface of issue 4 item 3).
struct Loads {
  Vec3 force;   // N, inertial axes
  Vec3 moment;  // N m, about the CG, inertial axes
};

struct RigidBodyRate {
  Vec3 velocity;      // d position / dt
  Vec3 acceleration;  // d velocity / dt
  Quat attitude;      // d q / dt
  Vec3 omega;         // d omega / dt, body axes
};

// Newton-Euler: m dv/dt = F + m g; J dw/dt + w x J w = M (body axes). `inertia_inverse` is J^-1.
RigidBodyRate rigid_body_rate(const MassProperties& mp, const Mat3& inertia_inverse, const RigidBodyState& s,
                              const Loads& loads, const Vec3& gravity_acceleration);

// One RK4 step of length dt; q is renormalised at the end.
RigidBodyState rk4_step(const MassProperties& mp, const RigidBodyState& s, const Loads& frozen_loads,
                        const GravityField& gravity, double dt);

}  // namespace freeflight::motion
