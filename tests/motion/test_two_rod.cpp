// Rizk & Lee's two-rod test of the (6+)DOF (thesis §1.2.6): a main rod of length 20 and a rod of length 8
// hinged to its end, mass centres at the midpoints, at rest in the XY plane; a moment about Z on the main
// rod and a constant force at both mass centres for 2 s, then free. The motion must stay in the plane, the
// relative angular rate must be periodic once the loads stop (in the CG frame the free system has one degree
// of freedom with conserved energy and angular momentum), and the whole history must agree with an
// independent formulation: Lagrange's equations of the planar two-link chain in generalized coordinates
// (X, Y, phi, beta), written out below.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "motion/multibody.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {

constexpr double l1 = 20.0, l2 = 8.0;
constexpr double m1 = 2.0, m2 = 0.8;                              // uniform rods of the same line density
constexpr double i1 = m1 * l1 * l1 / 12, i2 = m2 * l2 * l2 / 12;  // transverse moments about the mass centres
constexpr double radius = 0.1;  // thin rods; the axial moment m r^2 / 2 only keeps J positive definite
constexpr double load_end = 2.0;
constexpr double moment_z = 40.0;
const Vec3 force{0.6, 1.0, 0.0};  // on each mass centre, inertial axes

using Q4 = std::array<double, 4>;  // X, Y, phi, beta
struct Planar {
  Q4 q{}, qd{};
};

// Lagrange's equations M(q) qdd = Q - m2 J2^T c2, where J2 = d r2 / d q and c2 = -a phid^2 e(phi)
// - c (phid + betad)^2 e(phi + beta) is the velocity-product part of the rod-2 centre's acceleration.
Q4 planar_acceleration(const Planar& s, bool loaded) {
  const double a = l1 / 2, c = l2 / 2;
  const double phi = s.q[2], beta = s.q[3];
  const double n1x = -std::sin(phi), n1y = std::cos(phi);
  const double n2x = -std::sin(phi + beta), n2y = std::cos(phi + beta);
  // Rows of J2 (2 x 4): d r2 / d(X, Y, phi, beta).
  const double jx[4] = {1, 0, a * n1x + c * n2x, c * n2x};
  const double jy[4] = {0, 1, a * n1y + c * n2y, c * n2y};
  double m[4][4] = {};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) m[i][k] = m2 * (jx[i] * jx[k] + jy[i] * jy[k]);
  m[0][0] += m1;
  m[1][1] += m1;
  m[2][2] += i1 + i2;
  m[2][3] += i2;
  m[3][2] += i2;
  m[3][3] += i2;
  const double pd = s.qd[2], wd = s.qd[2] + s.qd[3];
  const double cx = -a * pd * pd * std::cos(phi) - c * wd * wd * std::cos(phi + beta);
  const double cy = -a * pd * pd * std::sin(phi) - c * wd * wd * std::sin(phi + beta);
  double rhs[4];
  for (int i = 0; i < 4; ++i) rhs[i] = -m2 * (jx[i] * cx + jy[i] * cy);
  if (loaded) {
    // Generalized forces: the force on rod 1's centre acts on (X, Y); on rod 2's centre through J2.
    rhs[0] += force.x;
    rhs[1] += force.y;
    rhs[2] += moment_z;
    for (int i = 0; i < 4; ++i) rhs[i] += jx[i] * force.x + jy[i] * force.y;
  }
  // Gaussian elimination (M is SPD, no pivoting needed).
  for (int k = 0; k < 4; ++k)
    for (int i = k + 1; i < 4; ++i) {
      const double f = m[i][k] / m[k][k];
      for (int j = k; j < 4; ++j) m[i][j] -= f * m[k][j];
      rhs[i] -= f * rhs[k];
    }
  Q4 x{};
  for (int i = 3; i >= 0; --i) {
    double v = rhs[i];
    for (int j = i + 1; j < 4; ++j) v -= m[i][j] * x[j];
    x[i] = v / m[i][i];
  }
  return x;
}

void planar_rk4(Planar& s, double h, bool loaded) {
  const auto f = [&](const Planar& x) { return std::pair{x.qd, planar_acceleration(x, loaded)}; };
  const auto add = [](const Planar& x, const std::pair<Q4, Q4>& k, double w) {
    Planar y = x;
    for (int i = 0; i < 4; ++i) {
      y.q[i] += w * k.first[i];
      y.qd[i] += w * k.second[i];
    }
    return y;
  };
  const auto k1 = f(s), k2 = f(add(s, k1, h / 2)), k3 = f(add(s, k2, h / 2)), k4 = f(add(s, k3, h));
  for (int i = 0; i < 4; ++i) {
    s.q[i] += h / 6 * (k1.first[i] + 2 * k2.first[i] + 2 * k3.first[i] + k4.first[i]);
    s.qd[i] += h / 6 * (k1.second[i] + 2 * k2.second[i] + 2 * k3.second[i] + k4.second[i]);
  }
}

MultibodyDefinition two_rods() {
  MultibodyDefinition def;
  def.name = "rod1";
  def.main = {m1, Mat3::diagonal(0.5 * m1 * radius * radius, i1, i1)};
  def.cg = {0, 0, 0};
  HingedComponent rod2;
  rod2.name = "rod2";
  rod2.mass = {m2, Mat3::diagonal(0.5 * m2 * radius * radius, i2, i2)};
  rod2.cg = {l1 / 2 + l2 / 2, 0, 0};  // own frame = main frame at zero angle: continues rod 1
  rod2.hinge_point = {l1 / 2, 0, 0};
  rod2.hinge_axis = {0, 0, 1};
  rod2.mode = HingeMode::free;
  def.components.push_back(rod2);
  return def;
}

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

TEST(TwoRod, RizkLeeAgreesWithLagrangeStaysPlanarAndBecomesPeriodic) {
  const MultibodyDefinition def = two_rods();
  MultibodyIntegrator integ(def, GravityField{{GravityModel::constant, 0.0}, 0.0, 0.0});
  MultibodyState s = initial_state(def, RigidBodyState{}, 0.0);
  Planar p;
  const double dt = 1e-3;
  const int steps = 60000;  // 60 s
  double worst_planar = 0, worst_angle = 0, worst_rate = 0, worst_pos = 0, max_beta = 0;
  std::vector<double> beta_rate;
  for (int n = 0; n < steps; ++n) {
    // The loads are on for whole steps up to t = 2 s, identically in both formulations.
    const bool loaded = n * dt < load_end - 0.5 * dt;
    ExternalLoads loads = integ.zero_loads();
    if (loaded) {
      // The force on rod 2's centre and the moment on rod 1; both about their own mass centres.
      loads.main = {force, {0, 0, moment_z}};
      loads.components[0] = {force, {}};
    }
    integ.step_frozen(s, n * dt, dt, loads);
    planar_rk4(p, dt, loaded);
    const double phi = 2.0 * std::atan2(s.main.attitude.z, s.main.attitude.w);
    worst_planar = std::max({worst_planar, std::abs(s.main.position.z), std::abs(s.main.velocity.z),
                             std::abs(s.main.omega.x), std::abs(s.main.omega.y), std::abs(s.main.attitude.x),
                             std::abs(s.main.attitude.y)});
    worst_pos =
        std::max({worst_pos, std::abs(s.main.position.x - p.q[0]), std::abs(s.main.position.y - p.q[1])});
    worst_angle =
        std::max({worst_angle, std::abs(wrap(phi - p.q[2])), std::abs(s.components[0].angle - p.q[3])});
    worst_rate =
        std::max({worst_rate, std::abs(s.main.omega.z - p.qd[2]), std::abs(s.components[0].rate - p.qd[3])});
    max_beta = std::max(max_beta, std::abs(p.q[3]));
    if (!loaded) beta_rate.push_back(s.components[0].rate);
  }
  // The loads moved it (metres and radians), so the agreement below is not between two resting systems.
  ASSERT_GT(std::abs(p.q[1]), 10.0);
  ASSERT_GT(max_beta, 0.3);
  // Out-of-plane quantities start at exactly 0 and every in-plane product keeps them 0: round-off only.
  EXPECT_LE(worst_planar, 1e-12);
  // Both are RK4 at the same step on the same ODE in different coordinates: their truncation errors differ at
  // O(dt^4) ~ 1e-12 per unit time times the solution's derivatives (rates ~1 rad/s, 40 s). 1e-8 leaves
  // margin; an error in either formulation (a missing coupling term) gives O(1e-2).
  EXPECT_LE(worst_pos, 1e-7);  // positions reach ~100 m
  EXPECT_LE(worst_angle, 1e-8);
  EXPECT_LE(worst_rate, 1e-8);

  // Periodicity of the relative rate: successive upward crossings of the mid level are equally spaced, and
  // at least 5 full periods fit in the 58 s.
  const auto [lo, hi] = std::minmax_element(beta_rate.begin(), beta_rate.end());
  ASSERT_GT(*hi - *lo, 0.05);
  const double level = 0.5 * (*lo + *hi);
  std::vector<double> up;
  for (std::size_t i = 1; i < beta_rate.size(); ++i)
    if (beta_rate[i - 1] < level && beta_rate[i] >= level)
      up.push_back(i - 1 + (level - beta_rate[i - 1]) / (beta_rate[i] - beta_rate[i - 1]));
  ASSERT_GE(up.size(), 6u) << "crossings found";
  RecordProperty("period_s", std::to_string((up.back() - up.front()) / (up.size() - 1) * dt));
  const double period = (up.back() - up.front()) / (up.size() - 1);
  for (std::size_t i = 1; i < up.size(); ++i)
    // Linear interpolation of crossings: O(dt^2 rate'') ~ 1e-6 steps; 1e-3 steps of the ~1e3-step period.
    EXPECT_NEAR(up[i] - up[i - 1], period, 1e-3) << "period " << i;
  // And the rate repeats over one period (sampled at the nearest step: error <= dt * max |rate'|).
  const std::size_t np = static_cast<std::size_t>(std::lround(period));
  double worst_repeat = 0, max_accel = 0;
  for (std::size_t i = 1; i + np < beta_rate.size(); ++i) {
    worst_repeat = std::max(worst_repeat, std::abs(beta_rate[i + np] - beta_rate[i]));
    max_accel = std::max(max_accel, std::abs(beta_rate[i] - beta_rate[i - 1]) / dt);
  }
  EXPECT_LE(worst_repeat, max_accel * dt);
}
