#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"
#include "motion/pose_source.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {

double max_abs(const Mat3& m) {
  double e = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(m(r, c)));
  return e;
}

// The rotation vector of a rotation matrix (angle below pi), for finite differences of attitudes.
Vec3 rotation_vector(const Mat3& r) {
  Quat q = Quat::from_matrix(r);
  if (q.w < 0) q = q * -1.0;
  const double s = norm(q.vector());
  if (s < 1e-300) return {};
  return (2.0 * std::atan2(s, q.w) / s) * q.vector();
}

struct Errors {
  double velocity, omega;
};

// Central differences of the pose over 2h against the source's velocity and omega at t:
//   v ~ (t(t+h) - t(t-h)) / 2h,  omega ~ log(R(t+h) R(t-h)^T) / 2h,  both with error O(h^2).
Errors fd_errors(const PoseSource& s, double t, double h) {
  const BodyKinematics k = evaluate(s, t), kp = evaluate(s, t + h), km = evaluate(s, t - h);
  const Vec3 v = (kp.pose.t - km.pose.t) / (2.0 * h);
  const Vec3 w = rotation_vector(kp.pose.R * transpose(km.pose.R)) / (2.0 * h);
  return {norm(v - k.velocity), norm(w - k.omega)};
}

// Two h, halved: each error must fall by about 4 (second order), and be small. A ratio in [3.5, 4.5]
// allows the next term of the expansion (O(h^4), 1/16 of the leading one's share at half h). A rate whose
// difference quotient is exact (a steady turn) shows round-off only, below 1e-11 at these h.
void expect_second_order(const PoseSource& s, double t, double h, double tol) {
  const Errors e1 = fd_errors(s, t, h), e2 = fd_errors(s, t, 0.5 * h);
  EXPECT_LT(e1.velocity, tol) << "t = " << t;
  EXPECT_LT(e1.omega, tol) << "t = " << t;
  const auto second_order = [&](double a, double b, const char* what) {
    if (a < 1e-11 && b < 1e-11) return;
    EXPECT_NEAR(a / b, 4.0, 0.5) << what << " at t = " << t;
  };
  second_order(e1.velocity, e2.velocity, "velocity");
  second_order(e1.omega, e2.omega, "omega");
}

// An uneven table of a motion with every derivative non-zero: a tumbling, drifting body.
PoseTable wobbly_table() {
  PoseTable p;
  const double times[] = {0.0, 0.13, 0.3, 0.38, 0.55, 0.8, 0.91, 1.2};
  for (double t : times) {
    p.time.push_back(t);
    p.position.push_back({std::sin(2.0 * t) + t * t, 0.5 * std::cos(3.0 * t), t * t * t - t});
    const Quat a = Quat::from_axis_angle({0, 0, 1}, 0.7 * t + 0.4 * std::sin(4.0 * t));
    const Quat b = Quat::from_axis_angle({1, 0.2, 0}, 0.5 * std::cos(2.5 * t));
    p.attitude.push_back(a * b);
  }
  return p;
}

}  // namespace

TEST(PoseSource, FixedPoseIsTheIdentityForEver) {
  const BodyKinematics k = evaluate(FixedPose{}, 12.5);
  EXPECT_EQ(max_abs(k.pose.R - Mat3::identity()), 0.0);
  EXPECT_EQ(k.pose.t, Vec3{});
  EXPECT_EQ(k.velocity, Vec3{});
  EXPECT_EQ(k.omega, Vec3{});
  EXPECT_TRUE(std::isinf(time_range(FixedPose{}).first) && time_range(FixedPose{}).first < 0);
  EXPECT_TRUE(std::isinf(time_range(FixedPose{}).last));
}

// The axis point moves with the translation only, every other point turns about it at omega.
TEST(PoseSource, ConstantRateTurnsAboutItsTranslatingPoint) {
  const ConstantRateMotion m{{0.3, -0.1, 0.05}, Vec3{0.2, 0.4, -0.9} * 0.8, {1.0, 2.0, -0.5}};
  const double t = 1.7;
  const BodyKinematics k = evaluate(m, t);
  const Vec3 p = k.pose.apply(m.point);
  EXPECT_NEAR(norm(p - (m.point + t * m.velocity)), 0.0, 1e-14);
  EXPECT_NEAR(norm(k.velocity_at(p) - m.velocity), 0.0, 1e-14);
  EXPECT_EQ(k.omega, m.omega);
  // A body point off the axis turns by |omega| t about it.
  const Vec3 x{2.0, -1.0, 0.5};
  const Mat3 r = to_matrix(Quat::from_axis_angle(m.omega, norm(m.omega) * t));
  EXPECT_NEAR(norm(k.pose.apply(x) - (r * (x - m.point) + m.point + t * m.velocity)), 0.0, 1e-14);
  expect_second_order(m, t, 1e-3, 1e-6);
}

// theta(t) = mean + A sin(w t + phase) about the axis through the point, which plunges along d.
TEST(PoseSource, OscillationEqualsItsClosedForm) {
  OscillationMotion m;
  m.point = {0.4, 0.1, 0.0};
  m.axis = normalized(Vec3{0.0, 0.3, 1.0});
  m.mean_angle = 2.0 * constants::deg;
  m.amplitude = 5.0 * constants::deg;
  m.frequency = 3.0;
  m.phase = 0.3;
  m.plunge_direction = {0.0, 1.0, 0.0};
  m.plunge_amplitude = 0.05;
  m.plunge_phase = 1.1;
  for (double t : {0.0, 0.37, 1.9, 4.2}) {
    const BodyKinematics k = evaluate(m, t);
    const double theta = m.mean_angle + m.amplitude * std::sin(m.frequency * t + m.phase);
    const double theta_rate = m.amplitude * m.frequency * std::cos(m.frequency * t + m.phase);
    const double h = m.plunge_amplitude * std::sin(m.frequency * t + m.plunge_phase);
    const double h_rate = m.plunge_amplitude * m.frequency * std::cos(m.frequency * t + m.plunge_phase);
    EXPECT_NEAR(max_abs(k.pose.R - to_matrix(Quat::from_axis_angle(m.axis, theta))), 0.0, 1e-15);
    const Vec3 p = k.pose.apply(m.point);
    EXPECT_NEAR(norm(p - (m.point + h * m.plunge_direction)), 0.0, 1e-15);
    EXPECT_NEAR(norm(k.omega - theta_rate * m.axis), 0.0, 1e-15);
    EXPECT_NEAR(norm(k.velocity_at(p) - h_rate * m.plunge_direction), 0.0, 1e-15);
    expect_second_order(m, t, 1e-3, 1e-6);
  }
}

// Not-a-knot ends reproduce any cubic, the parabola through 3 rows, the line through 2, exactly.
TEST(PoseSource, TablePositionReproducesPolynomialsOfItsOrder) {
  const auto cubic = [](double t) { return Vec3{1 + 2 * t - t * t + 0.5 * t * t * t, -t * t * t, 3 * t}; };
  const auto cubic_rate = [](double t) { return Vec3{2 - 2 * t + 1.5 * t * t, -3 * t * t, 3.0}; };
  PoseTable p;
  for (double t : {0.0, 0.1, 0.45, 0.5, 1.3, 2.0}) {
    p.time.push_back(t);
    p.position.push_back(cubic(t));
    p.attitude.push_back(Quat::identity());
  }
  for (double t : {0.0, 0.03, 0.2, 0.47, 0.9, 1.99, 2.0}) {
    const BodyKinematics k = evaluate(p, t);
    EXPECT_NEAR(norm(k.pose.t - cubic(t)), 0.0, 1e-13) << t;
    EXPECT_NEAR(norm(k.velocity - cubic_rate(t)), 0.0, 1e-12) << t;
  }
  const auto parabola = [](double t) { return Vec3{t * t - 1, 2 * t, 0.5 - 3 * t * t}; };
  PoseTable q{{0.0, 0.3, 1.0}, {parabola(0.0), parabola(0.3), parabola(1.0)}, {{}, {}, {}}};
  for (double t : {0.1, 0.5, 0.95}) {
    EXPECT_NEAR(norm(evaluate(q, t).pose.t - parabola(t)), 0.0, 1e-14) << t;
    EXPECT_NEAR(norm(evaluate(q, t).velocity - Vec3{2 * t, 2.0, -6 * t}), 0.0, 1e-13) << t;
  }
  PoseTable line{{1.0, 3.0}, {{0, 0, 0}, {2, -4, 1}}, {{}, {}}};
  EXPECT_NEAR(norm(evaluate(line, 2.5).pose.t - Vec3{1.5, -3.0, 0.75}), 0.0, 1e-15);
  EXPECT_NEAR(norm(evaluate(line, 1.2).velocity - Vec3{1.0, -2.0, 0.5}), 0.0, 1e-15);
}

// A steady rotation sampled at uneven times comes back exactly: every interval's mean rate is the rate,
// so the node rates are too and the tangent-space cubic is the straight line r = omega (t - t_i).
TEST(PoseSource, TableReproducesASteadyRotation) {
  const Vec3 omega{0.3, -1.1, 0.6};
  PoseTable p;
  for (double t : {0.0, 0.2, 0.25, 0.7, 1.0, 1.6}) {
    p.time.push_back(t);
    p.position.push_back({});
    p.attitude.push_back(Quat::from_rotation_vector(omega * t));
  }
  for (double t : {0.05, 0.22, 0.5, 1.3, 1.6}) {
    const BodyKinematics k = evaluate(p, t);
    EXPECT_NEAR(max_abs(k.pose.R - to_matrix(Quat::from_rotation_vector(omega * t))), 0.0, 1e-14) << t;
    EXPECT_NEAR(norm(k.omega - omega), 0.0, 1e-13) << t;
  }
}

TEST(PoseSource, TableRowsAreReproduced) {
  const PoseTable p = wobbly_table();
  for (std::size_t i = 0; i < p.time.size(); ++i) {
    const BodyKinematics k = evaluate(p, p.time[i]);
    EXPECT_EQ(k.pose.t, p.position[i]) << "row " << i + 1;
    // The row's quaternion, normalised (already unit within an ulp or two).
    EXPECT_LT(max_abs(k.pose.R - to_matrix(p.attitude[i])), 4e-16) << "row " << i + 1;
  }
}

// Velocity and omega are the derivatives of the interpolated pose, inside every interval (across a row
// the attitude is C1 only, so a central difference straddling it is first order there).
TEST(PoseSource, TableVelocityAndOmegaAreThePoseDerivatives) {
  const PoseSource p = wobbly_table();
  const PoseTable& table = std::get<PoseTable>(p);
  for (std::size_t i = 0; i + 1 < table.time.size(); ++i) {
    const double a = table.time[i], b = table.time[i + 1];
    // h well inside the interval (at least 0.08 long); the errors, O(h^2 x third derivatives of order 10),
    // are below 1e-4 at h = 2e-3, and round-off (1e-16 / h) stays far below them.
    expect_second_order(p, a + 0.37 * (b - a), 2e-3, 1e-4);
  }
}

TEST(PoseSource, TableVelocityAndOmegaAreContinuousAcrossRows) {
  const PoseTable p = wobbly_table();
  // Either side of a row by 1e-9: the rates change by (second derivative, order 100) x 2e-9 at most.
  for (std::size_t i = 1; i + 1 < p.time.size(); ++i) {
    const BodyKinematics lo = evaluate(p, p.time[i] - 1e-9), hi = evaluate(p, p.time[i] + 1e-9);
    EXPECT_LT(norm(lo.velocity - hi.velocity), 1e-6) << "row " << i + 1;
    EXPECT_LT(norm(lo.omega - hi.omega), 1e-6) << "row " << i + 1;
    // And a jump would show: the rates themselves are of order 1.
    EXPECT_GT(norm(hi.omega), 0.1);
  }
}

// q and -q are the same attitude: a table whose rows flip sign interpolates as the one that does not.
TEST(PoseSource, TableTakesOutQuaternionSignFlips) {
  const PoseTable p = wobbly_table();
  PoseTable flipped = p;
  for (std::size_t i = 1; i < flipped.attitude.size(); i += 2)
    flipped.attitude[i] = flipped.attitude[i] * -1.0;
  for (double t : {0.05, 0.2, 0.31, 0.6, 0.95, 1.19}) {
    const BodyKinematics a = evaluate(p, t), b = evaluate(flipped, t);
    EXPECT_LT(max_abs(a.pose.R - b.pose.R), 1e-14) << t;
    EXPECT_LT(norm(a.omega - b.omega), 1e-13) << t;
  }
}

TEST(PoseSource, TableRefusesTimesOutsideItsRange) {
  const PoseTable p = wobbly_table();
  EXPECT_EQ(time_range(p).first, 0.0);
  EXPECT_EQ(time_range(p).last, 1.2);
  EXPECT_THROW(evaluate(p, -0.01), std::domain_error);
  EXPECT_THROW(evaluate(p, 1.2001), std::domain_error);
  EXPECT_THROW(evaluate(p, std::nan("")), std::domain_error);
  EXPECT_NO_THROW(evaluate(p, 0.0));
  EXPECT_NO_THROW(evaluate(p, 1.2));
  // A run's summed time steps may pass the end by round-off: taken as the end.
  EXPECT_EQ(evaluate(p, 1.2 * (1 + 1e-15)).pose.t, p.position.back());
}

TEST(PoseSource, CheckPoseTableNamesTheRow) {
  const PoseTable good = wobbly_table();
  EXPECT_EQ(check_pose_table(good), "");
  PoseTable t = good;
  t.attitude.pop_back();
  EXPECT_EQ(check_pose_table(t),
            "the table has 8 times, 8 positions and 7 attitudes; expected one of each per row");
  EXPECT_EQ(check_pose_table(PoseTable{{0.0}, {{}}, {{}}}),
            "the table has 1 row; expected at least 2 (a pose history)");
  t = good;
  t.time[3] = t.time[2];
  EXPECT_EQ(check_pose_table(t),
            "row 4: time 0.3 is not after row 3's 0.3; expected strictly increasing times");
  t = good;
  t.time[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_pose_table(t), "row 2: time inf; expected a finite number");
  t = good;
  t.position[4].y = std::nan("");
  EXPECT_EQ(check_pose_table(t).substr(0, 17), "row 5: position (");
  EXPECT_NE(check_pose_table(t).find(", nan, "), std::string::npos);
  EXPECT_NE(check_pose_table(t).find("expected finite coordinates"), std::string::npos);
  t = good;
  t.attitude[6] = t.attitude[6] * 1.001;
  EXPECT_EQ(check_pose_table(t),
            "row 7: attitude quaternion of norm 1.001; expected a unit quaternion (norm 1 within 1e-6)");
}

// Rows far apart in attitude (1.3 to 1.9 rad between rows, about changing axes): the tangent-space
// cubic and its Jacobians stay exact away from small angles.
TEST(PoseSource, TableWithLargeTurnsBetweenRows) {
  PoseTable p;
  for (int r = 0; r < 6; ++r) {
    const double t = 0.5 * r;
    p.time.push_back(t);
    p.position.push_back({t, 0, 0});
    p.attitude.push_back(Quat::from_axis_angle({std::cos(t), std::sin(t), 0.5}, 2.5 * t + 0.3 * t * t));
  }
  for (std::size_t i = 0; i + 1 < p.time.size(); ++i) {
    const double step =
        norm(rotation_vector(to_matrix(p.attitude[i + 1]) * transpose(to_matrix(p.attitude[i]))));
    EXPECT_GT(step, 1.0) << "row " << i + 1;
    // O(h^2 x third derivatives of order 10): measured 1e-5 to 4e-5 at h = 2e-3.
    expect_second_order(p, p.time[i] + 0.41 * 0.5, 2e-3, 1e-4);
    if (i > 0) {
      const BodyKinematics lo = evaluate(p, p.time[i] - 1e-9), hi = evaluate(p, p.time[i] + 1e-9);
      EXPECT_LT(norm(lo.omega - hi.omega), 1e-6) << "row " << i + 1;  // measured 1e-8, |omega| ~ 3
    }
  }
}
