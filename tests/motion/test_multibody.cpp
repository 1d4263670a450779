#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "core/euler.hpp"
#include "motion/multibody.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {

GravityField no_gravity() {
  GravityField g;
  g.gravity.g0 = 0.0;
  return g;
}

HingedComponent fin(const std::string& name, const Vec3& axis, double t0, double rate) {
  HingedComponent c;
  c.name = name;
  c.mass = {1.4, inertia_tensor(0.012, 0.006, 0.017, 0.001, -0.0005, 0.0008)};
  c.cg = {0.05, 0.25, 0.01};
  c.hinge_point = {2.1, 0.05, 0.0};
  c.hinge_axis = normalized(axis);
  c.initial_angle = 0.1;
  c.mode = HingeMode::prescribed;
  // Deploy, then the additional cycle takes it back part way (thesis Appendix B.4).
  c.cycles = {{t0, t0 + 0.1, t0 + 0.25, t0 + 0.3, rate},
              {t0 + 0.4, t0 + 0.45, t0 + 0.5, t0 + 0.6, -0.6 * rate}};
  return c;
}

MultibodyDefinition store_with_fins(std::vector<HingedComponent> fins) {
  MultibodyDefinition def;
  def.name = "store";
  def.main = {120.0, inertia_tensor(1.1, 24.0, 25.0, 0.3, -0.2, 0.15)};
  def.cg = {1.2, 0.01, -0.02};
  def.components = std::move(fins);
  return def;
}

RigidBodyState moving_main() {
  RigidBodyState s;
  s.position = {1.0, 2.0, 3.0};
  s.velocity = {30.0, -4.0, 2.0};
  s.attitude = to_quat(Euler321{0.2, -0.1, 0.3});
  s.omega = {3.0, -0.4, 0.7};
  return s;
}

}  // namespace

// Without components the multibody system is the rigid body of rigid_body.hpp: identical steps to round-off.
TEST(Multibody, WithoutComponentsEqualsTheRigidBody) {
  const MultibodyDefinition def = store_with_fins({});
  GravityField g;
  MultibodyIntegrator integ(def, g);
  MultibodyState s = initial_state(def, moving_main(), 0.0);
  RigidBodyState r = moving_main();
  ExternalLoads loads = integ.zero_loads();
  loads.main = {{100.0, -30.0, 5.0}, {2.0, 7.0, -1.0}};
  for (int n = 0; n < 200; ++n) {
    integ.step_frozen(s, n * 1e-3, 1e-3, loads);
    r = rk4_step(def.main, r, loads.main, g, 1e-3);
  }
  // Two evaluation orders of the same arithmetic (Cholesky vs J^-1): ~1e-15 per step.
  EXPECT_LE(norm(s.main.position - r.position), 1e-12 * norm(r.position));
  EXPECT_LE(norm(s.main.omega - r.omega), 1e-12 * norm(r.omega));
  EXPECT_LE(std::sqrt(norm2(s.main.attitude + r.attitude * -1.0)), 1e-12);
}

// Two fins in prescribed motion (each with an additional cycle) on a tumbling, free-floating store with no
// loads: a closed system, so total momentum, the system CG velocity and the angular momentum about the system
// CG are constant. RK4 conserves them to its truncation error, (|w| dt)^5 ~ 1e-15 per step at dt = 1e-4 (the
// steps are split at the profile corners, without which the jump in hinge acceleration would cost O(dt)
// per corner), so the bounds 1e-10 and 1e-9 test the coupling: dropping any term of the fin
// reactions (e.g. the Coriolis term 2 w x u) gives errors of 1e-3.
TEST(Multibody, PrescribedFinsKeepMomentumOfAFreeFloatingStore) {
  const MultibodyDefinition def =
      store_with_fins({fin("fin1", {0, 0.5, 0.5}, 0.05, 4.0), fin("fin2", {0, -0.5, 0.5}, 0.12, -3.0)});
  MultibodyIntegrator integ(def, no_gravity());
  MultibodyState s = initial_state(def, moving_main(), 0.0);
  const SystemMomentum m0 = system_momentum(def, s);
  const double dt = 1e-4;
  double worst_p = 0, worst_v = 0, worst_l = 0;
  const ExternalLoads none = integ.zero_loads();
  for (int n = 0; n < 12000; ++n) {
    integ.step_frozen(s, n * dt, dt, none);
    const SystemMomentum m = system_momentum(def, s);
    worst_p = std::max(worst_p, norm(m.linear - m0.linear) / norm(m0.linear));
    worst_v = std::max(worst_v, norm(m.cg_velocity - m0.cg_velocity) / norm(m0.cg_velocity));
    worst_l = std::max(worst_l, norm(m.angular - m0.angular) / norm(m0.angular));
  }
  // The fins really moved, and the main body's own velocity changed (the test is not vacuous).
  EXPECT_GT(std::abs(s.components[0].angle - 0.1), 0.1);
  EXPECT_GT(norm(s.main.velocity - moving_main().velocity), 1e-4);
  EXPECT_LE(worst_p, 1e-10);
  EXPECT_LE(worst_v, 1e-10);
  EXPECT_LE(worst_l, 1e-9);
}

// Free fins with springs, a damper on one and stops on the other, started moving: still a closed system.
// Energy is conserved too when nothing dissipates (no damper, stops not reached): checked separately.
TEST(Multibody, FreeFinsKeepMomentumAndEnergy) {
  for (const bool dissipative : {false, true}) {
    HingedComponent a = fin("a", {0, 0.5, 0.5}, 0.0, 0.0), b = fin("b", {0.2, -0.5, 0.5}, 0.0, 0.0);
    for (HingedComponent* c : {&a, &b}) {
      c->mode = HingeMode::free;
      c->cycles.clear();
      c->free.spring_stiffness = 3.0;
      c->free.spring_rest_angle = 0.0;
    }
    if (dissipative) {
      a.free.damping = 0.05;
      b.free.has_stops = true;
      b.free.min_angle = -0.05;
      b.free.max_angle = 0.05;
      b.free.stop_stiffness = 50.0;
      b.free.stop_damping = 0.1;
    }
    a.mount = RigidTransform::from(to_quat(Euler321{0.1, 0.2, 0.3}), {0.01, 0.0, 0.02});
    const MultibodyDefinition def = store_with_fins({a, b});
    MultibodyIntegrator integ(def, no_gravity());
    MultibodyState s = initial_state(def, moving_main(), 0.0);
    s.components[0].rate = 2.0;
    s.components[1].rate = -1.0;
    const auto energy = [&](const MultibodyState& x) {
      // Kinetic energy of all bodies plus the springs' potential energy.
      const Mat3 r = to_matrix(x.main.attitude);
      double e = 0.5 * def.main.mass * norm2(x.main.velocity) +
                 0.5 * dot(x.main.omega, def.main.inertia * x.main.omega);
      for (std::size_t j = 0; j < 2; ++j) {
        const HingedComponent& c = def.components[j];
        const ComponentPose p = component_pose(c, x.components[j].angle);
        const Vec3 v =
            x.main.velocity + r * (cross(x.main.omega, p.cg - def.cg) +
                                   x.components[j].rate * cross(c.hinge_axis, p.cg - c.hinge_point));
        const Vec3 w = x.main.omega + x.components[j].rate * c.hinge_axis;
        e += 0.5 * c.mass.mass * norm2(v) + 0.5 * dot(w, p.inertia * w) +
             0.5 * c.free.spring_stiffness * x.components[j].angle * x.components[j].angle;
      }
      return e;
    };
    const SystemMomentum m0 = system_momentum(def, s);
    const double e0 = energy(s);
    const double dt = 1e-4;
    double worst_p = 0, worst_l = 0;
    const ExternalLoads none = integ.zero_loads();
    for (int n = 0; n < 10000; ++n) {
      integ.step_frozen(s, n * dt, dt, none);
      const SystemMomentum m = system_momentum(def, s);
      worst_p = std::max(worst_p, norm(m.linear - m0.linear) / norm(m0.linear));
      worst_l = std::max(worst_l, norm(m.angular - m0.angular) / norm(m0.angular));
    }
    EXPECT_LE(worst_p, 1e-10);
    EXPECT_LE(worst_l, 1e-9);
    if (dissipative) {
      EXPECT_LT(energy(s), e0 * (1.0 - 1e-6));  // the damper and the stops dissipated
    } else {
      EXPECT_NEAR(energy(s) / e0, 1.0, 1e-9);  // RK4 truncation ~1e-15 per step, as above
    }
  }
}

// The reported hinge reaction: with a free hinge its moment along the axis is the hinge law's moment, and
// the sum of reactions balances the main body's equations (F_main + sum of -R_j = m_s a_s).
TEST(Multibody, HingeReactionsBalanceTheMainBody) {
  HingedComponent a = fin("a", {0, 0.5, 0.5}, 0.0, 0.0);
  a.mode = HingeMode::free;
  a.cycles.clear();
  a.free.spring_stiffness = 5.0;
  a.free.damping = 0.3;
  HingedComponent b = fin("b", {0.1, -0.5, 0.5}, 0.0, 2.0);
  const MultibodyDefinition def = store_with_fins({a, b});
  GravityField g;
  MultibodyIntegrator integ(def, g);
  MultibodyState s = initial_state(def, moving_main(), 0.05);
  s.components[0].rate = 1.3;
  ExternalLoads loads = integ.zero_loads();
  loads.main = {{50, -20, 10}, {3, 1, -2}};
  loads.components[0] = {{-5, 2, 1}, {0.2, -0.1, 0.3}};
  MultibodyRate rate;
  rate.components.resize(2);
  std::array<HingeReaction, 2> reactions;
  integ.evaluate(0.05, s, loads, false, rate, reactions.data());
  const double q = free_hinge_moment(a.free, s.components[0].angle, s.components[0].rate);
  // A handful of products of O(100) numbers: 1e-11 absolute.
  EXPECT_NEAR(dot(reactions[0].moment, a.hinge_axis), q, 1e-11);
  // Main body, body axes: m_s a_s = R^T (F + m_s g) - sum R_j.
  const Mat3 rt = transpose(to_matrix(s.main.attitude));
  const Vec3 lhs = def.main.mass * (rt * rate.main.acceleration);
  const Vec3 rhs = rt * (loads.main.force + def.main.mass * g.acceleration(s.main.position)) -
                   reactions[0].force - reactions[1].force;
  EXPECT_LE(norm(lhs - rhs), 1e-10 * norm(lhs));
}

// Held by the carriage: the main body does not move; prescribed components still follow their profile.
TEST(Multibody, HeldMainBodyStaysAtRest) {
  const MultibodyDefinition def = store_with_fins({fin("fin1", {0, 0.5, 0.5}, 0.0, 4.0)});
  GravityField g;
  MultibodyIntegrator integ(def, g);
  RigidBodyState rest;
  rest.position = {1, 2, 3};
  MultibodyState s = initial_state(def, rest, 0.0);
  for (int n = 0; n < 100; ++n) integ.step_frozen(s, n * 1e-3, 1e-3, integ.zero_loads(), true);
  EXPECT_EQ(s.main.position, rest.position);
  EXPECT_EQ(s.main.velocity, Vec3{});
  EXPECT_NEAR(s.components[0].angle, 0.1 + prescribed_kinematics(def.components[0].cycles, 0.1).angle, 1e-15);
}
