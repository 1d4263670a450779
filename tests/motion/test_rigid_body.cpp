#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/euler.hpp"
#include "motion/rigid_body.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {

GravityField constant_gravity() { return GravityField{}; }  // g0 along -y

Vec3 angular_momentum_inertial(const MassProperties& mp, const RigidBodyState& s) {
  return rotate(s.attitude, mp.inertia * s.omega);
}
double kinetic_energy_rotation(const MassProperties& mp, const RigidBodyState& s) {
  return 0.5 * dot(s.omega, mp.inertia * s.omega);
}

// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean:
// K = pi / (2 AGM(1, sqrt(1 - k^2))). The AGM converges quadratically; 1e-16 relative stop.
double elliptic_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  while (std::abs(a - b) > 1e-16 * a) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return std::numbers::pi / (2.0 * a);
}

// A rotation mixing all three axes, so that a diagonal principal tensor gets non-zero products.
Mat3 mixing_rotation() { return to_matrix(Euler321{0.4, -0.3, 1.1}); }

}  // namespace

TEST(RigidBody, InertiaTensorSignConvention) {
  const Mat3 j = inertia_tensor(1, 2, 3, 0.1, 0.2, 0.3);
  EXPECT_EQ(j(0, 1), -0.1);
  EXPECT_EQ(j(1, 0), -0.1);
  EXPECT_EQ(j(0, 2), -0.2);
  EXPECT_EQ(j(1, 2), -0.3);
}

TEST(RigidBody, InertiaValidation) {
  EXPECT_TRUE(is_positive_definite(Mat3::diagonal(1, 2, 2.5)));
  EXPECT_FALSE(is_positive_definite(Mat3::diagonal(1, -2, 2.5)));
  EXPECT_FALSE(is_positive_definite(inertia_tensor(1, 1, 1, 2, 0, 0)));
  EXPECT_TRUE(satisfies_triangle_inequality(Mat3::diagonal(1, 2, 2.5)));
  EXPECT_TRUE(satisfies_triangle_inequality(Mat3::diagonal(1, 2, 3)));     // thin disc: equality
  EXPECT_FALSE(satisfies_triangle_inequality(Mat3::diagonal(1, 2, 3.1)));  // no mass distribution has it
  // Rotated: the check works on principal moments, not the diagonal.
  const Mat3 p = mixing_rotation();
  EXPECT_FALSE(satisfies_triangle_inequality(p * Mat3::diagonal(1, 2, 3.1) * transpose(p)));
  EXPECT_TRUE(satisfies_triangle_inequality(p * Mat3::diagonal(1, 2, 2.9) * transpose(p)));
  const auto e = symmetric_eigenvalues(p * Mat3::diagonal(3, 1, 2) * transpose(p));
  // Closed-form eigenvalues: round-off of a few ulps of the trace.
  EXPECT_NEAR(e[0], 1.0, 1e-13);
  EXPECT_NEAR(e[1], 2.0, 1e-13);
  EXPECT_NEAR(e[2], 3.0, 1e-13);
}

// RK4 integrates a polynomial of degree <= 4 exactly, so a vacuum drop and throw under constant gravity
// must follow the parabola to round-off: 1e-10 relative leaves room for 1000 steps of accumulation at
// ~1e-16 each, yet any O(dt) error in how gravity enters (e.g. evaluated once per step at the wrong point)
// would show at 1e-4.
TEST(RigidBody, VacuumDropAndThrowFollowTheParabola) {
  MassProperties mp{907.0, inertia_tensor(30, 400, 410, 1, -2, 0.5)};
  const GravityField g = constant_gravity();
  for (const Vec3 v0 : {Vec3{0, 0, 0}, Vec3{120.0, 35.0, -14.0}}) {
    RigidBodyState s;
    s.position = {3.0, -2.0, 1.0};
    s.velocity = v0;
    const Vec3 x0 = s.position;
    const double dt = 0.01;
    for (int n = 1; n <= 1000; ++n) {
      s = rk4_step(mp, s, Loads{}, g, dt);
      const double t = n * dt;
      const Vec3 exact = x0 + v0 * t + Vec3{0, -0.5 * constants::g0 * t * t, 0};
      const Vec3 v_exact = v0 + Vec3{0, -constants::g0 * t, 0};
      ASSERT_LE(norm(s.position - exact), 1e-10 * norm(exact)) << "step " << n;
      ASSERT_LE(norm(s.velocity - v_exact), 1e-10 * norm(v_exact)) << "step " << n;
    }
  }
}

// Torque-free tumbling: kinetic energy and inertial angular momentum are invariants. RK4 is not
// symplectic, so they drift by O((w dt)^5) per step; at 4000 steps a turn that is ~1e-12 over the 1000
// turns, and 1e-9 is the bound. A wrong gyroscopic term (e.g. J w x w) breaks both at O(1).
TEST(RigidBody, TorqueFreeBodyConservesEnergyAndAngularMomentum) {
  const Mat3 p = mixing_rotation();
  MassProperties mp{10.0, p * Mat3::diagonal(2.0, 3.0, 4.5) * transpose(p)};
  ASSERT_NE(mp.inertia(0, 1), 0.0);
  ASSERT_NE(mp.inertia(1, 2), 0.0);
  RigidBodyState s;
  s.omega = {1.0, 2.0, 2.5};  // rad/s; |w| ~ 3.35, one turn ~ 1.9 s
  GravityField g;
  g.gravity.g0 = 0.0;
  const double turn = 2.0 * std::numbers::pi / norm(s.omega);
  const int steps_per_turn = 4000;
  const double dt = turn / steps_per_turn;
  const double e0 = kinetic_energy_rotation(mp, s);
  const Vec3 l0 = angular_momentum_inertial(mp, s);
  double worst_e = 0, worst_l = 0;
  for (int n = 0; n < 1000 * steps_per_turn; ++n) {
    s = rk4_step(mp, s, Loads{}, g, dt);
    if (n % steps_per_turn == 0) {
      worst_e = std::max(worst_e, std::abs(kinetic_energy_rotation(mp, s) - e0) / e0);
      worst_l = std::max(worst_l, norm(angular_momentum_inertial(mp, s) - l0) / norm(l0));
    }
  }
  worst_e = std::max(worst_e, std::abs(kinetic_energy_rotation(mp, s) - e0) / e0);
  worst_l = std::max(worst_l, norm(angular_momentum_inertial(mp, s) - l0) / norm(l0));
  EXPECT_LE(worst_e, 1e-9);
  EXPECT_LE(worst_l, 1e-9);
  RecordProperty("energy_drift", std::to_string(worst_e));
  RecordProperty("momentum_drift", std::to_string(worst_l));
}

// Spin near the intermediate axis flips periodically (the tennis-racket effect). With I1 < I2 < I3 and
// L^2 > 2 E I2, w2 = A sn(lambda t), lambda = sqrt((I3 - I2)(L^2 - 2 E I1) / (I1 I2 I3)),
// k^2 = (I2 - I1)(2 E I3 - L^2) / ((I3 - I2)(L^2 - 2 E I1)) (Landau & Lifshitz, Mechanics §37): w2 changes
// sign every 2 K(k) / lambda. Zero crossings are located by linear interpolation between steps, an error
// O(dt^2 w2'') << 1e-6 s at the step below; RK4's phase error over ~10 flips is ~1e-9 relative; 1e-4 is the
// issue's bound, and a 1 % error in the period would come from any error in the gyroscopic coupling.
TEST(RigidBody, IntermediateAxisFlipPeriodMatchesEllipticSolution) {
  const double i1 = 2.0, i2 = 3.0, i3 = 4.5;
  const Mat3 p = mixing_rotation();  // body axes = p * principal axes
  MassProperties mp{1.0, p * Mat3::diagonal(i1, i2, i3) * transpose(p)};
  const Vec3 w_principal{0.02, 2.0, 0.05};
  RigidBodyState s;
  s.omega = p * w_principal;
  const double e2 = i1 * w_principal.x * w_principal.x + i2 * w_principal.y * w_principal.y +
                    i3 * w_principal.z * w_principal.z;  // 2 E
  const double l2 =
      std::pow(i1 * w_principal.x, 2) + std::pow(i2 * w_principal.y, 2) + std::pow(i3 * w_principal.z, 2);
  ASSERT_GT(l2, e2 * i2);  // the branch of the formula above
  const double lambda = std::sqrt((i3 - i2) * (l2 - e2 * i1) / (i1 * i2 * i3));
  const double k = std::sqrt((i2 - i1) * (e2 * i3 - l2) / ((i3 - i2) * (l2 - e2 * i1)));
  const double half_period = 2.0 * elliptic_k(k) / lambda;

  GravityField g;
  g.gravity.g0 = 0.0;
  const double dt = 1e-3;
  std::vector<double> crossings;
  double t = 0.0;
  double w2_old = dot(p.column(1), s.omega);
  while (crossings.size() < 11 && t < 2000.0) {
    s = rk4_step(mp, s, Loads{}, g, dt);
    t += dt;
    const double w2 = dot(p.column(1), s.omega);
    if ((w2 < 0) != (w2_old < 0)) crossings.push_back(t - dt * w2 / (w2 - w2_old));
    w2_old = w2;
  }
  ASSERT_EQ(crossings.size(), 11u);
  const double measured = (crossings.back() - crossings.front()) / 10.0;
  EXPECT_NEAR(measured / half_period, 1.0, 1e-4) << "measured " << measured << " s, analytic " << half_period;
}

// Isotropic inertia: w stays constant and q(t) = q0 (x) exp(w t / 2) exactly. RK4 on this linear ODE has a
// local error (|w| dt)^5 / 120 ~ 1e-17 at the step below, so after 5000 steps the error is round-off; 1e-10.
TEST(RigidBody, ConstantRatesWithIsotropicInertiaMatchClosedForm) {
  MassProperties mp{5.0, Mat3::diagonal(2.0, 2.0, 2.0)};
  RigidBodyState s;
  s.attitude = to_quat(Euler321{0.3, 0.2, -0.1});
  s.omega = {0.7, -1.3, 2.1};
  const Quat q0 = s.attitude;
  GravityField g;
  g.gravity.g0 = 0.0;
  const double dt = 1e-3;
  double worst = 0;
  for (int n = 1; n <= 5000; ++n) {
    s = rk4_step(mp, s, Loads{}, g, dt);
    const Quat exact = q0 * Quat::from_rotation_vector(s.omega * (n * dt));
    const Quat d = s.attitude + exact * -1.0;
    worst = std::max(worst, std::sqrt(norm2(d)));
  }
  EXPECT_LE(worst, 1e-10);
  EXPECT_EQ(s.omega, (Vec3{0.7, -1.3, 2.1}));
}

// A constant force and moment: v grows linearly, and about a principal axis w grows linearly too.
TEST(RigidBody, ConstantLoadsAccelerateAsNewtonSays) {
  MassProperties mp{4.0, Mat3::diagonal(1.0, 2.0, 3.0)};
  GravityField g;
  g.gravity.g0 = 0.0;
  RigidBodyState s;
  const Loads loads{{8.0, 0, 0}, {0, 0, 6.0}};
  for (int n = 0; n < 100; ++n) s = rk4_step(mp, s, loads, g, 0.01);
  EXPECT_NEAR(s.velocity.x, 2.0, 1e-12);                        // F/m t
  EXPECT_NEAR(s.position.x, 1.0, 1e-12);                        // F/(2m) t^2
  EXPECT_NEAR(s.omega.z, 2.0, 1e-12);                           // M/Izz t
  EXPECT_NEAR(euler321_from_quat(s.attitude).yaw, 1.0, 1e-10);  // M/(2 Izz) t^2
}
