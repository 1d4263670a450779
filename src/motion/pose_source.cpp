#include "motion/pose_source.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/mat3.hpp"

namespace freeflight::motion {

namespace {

// A run sums its time steps one by one; the sum may pass a table's last time by round-off. Times within
// this fraction of the table's span beyond either end are taken as the end itself.
constexpr double end_slack = 1e-9;

// The rotation R about the axis through `point`, then the translation `shift`: pose and the velocity of
// its origin when R turns at omega (parent axes) and the shift moves at `shift_rate`.
BodyKinematics turning_about(const Quat& q, const Vec3& omega, const Vec3& point, const Vec3& shift,
                             const Vec3& shift_rate) {
  const Mat3 r = to_matrix(q);
  BodyKinematics k;
  k.pose = RigidTransform::translation(shift) * RigidTransform::rotation_about(r, point);
  // The origin is at shift + point - R point: its rate is shift_rate - omega x (R point).
  k.velocity = shift_rate - cross(omega, r * point);
  k.omega = omega;
  return k;
}

BodyKinematics evaluate_constant(const ConstantRateMotion& m, double t) {
  return turning_about(Quat::from_rotation_vector(m.omega * t), m.omega, m.point, m.velocity * t, m.velocity);
}

BodyKinematics evaluate_oscillation(const OscillationMotion& m, double t) {
  const double arg = m.frequency * t + m.phase;
  const double theta = m.mean_angle + m.amplitude * std::sin(arg);
  const double theta_rate = m.amplitude * m.frequency * std::cos(arg);
  const double parg = m.frequency * t + m.plunge_phase;
  const double h = m.plunge_amplitude * std::sin(parg);
  const double h_rate = m.plunge_amplitude * m.frequency * std::cos(parg);
  return turning_about(Quat::from_axis_angle(m.axis, theta), theta_rate * m.axis, m.point,
                       h * m.plunge_direction, h_rate * m.plunge_direction);
}

// --- The position spline: C2 cubic, not-a-knot ends, as node slopes of a piecewise cubic Hermite. ---

// Slopes of the not-a-knot cubic spline through (t[i], y[i]) (de Boor's end conditions, so the system is
// tridiagonal); the parabola for 3 rows, the line for 2.
std::vector<Vec3> spline_slopes(const std::vector<double>& t, const std::vector<Vec3>& y) {
  const std::size_t n = t.size();
  std::vector<double> h(n - 1);
  std::vector<Vec3> d(n - 1);  // the chord slopes
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = t[i + 1] - t[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  std::vector<Vec3> s(n);
  if (n == 2) {
    s[0] = s[1] = d[0];
    return s;
  }
  if (n == 3) {
    // p(t) = y0 + d0 (t - t0) + c (t - t0)(t - t1): p'(t) = d0 + c (2 t - t0 - t1).
    const Vec3 c = (d[1] - d[0]) / (t[2] - t[0]);
    for (std::size_t i = 0; i < 3; ++i) s[i] = d[0] + (2.0 * t[i] - t[0] - t[1]) * c;
    return s;
  }
  // Row i: sub[i] s[i-1] + diag[i] s[i] + sup[i] s[i+1] = rhs[i].
  std::vector<double> sub(n, 0.0), diag(n, 0.0), sup(n, 0.0);
  std::vector<Vec3> rhs(n);
  diag[0] = h[1];
  sup[0] = h[0] + h[1];
  rhs[0] = ((h[0] + 2.0 * (h[0] + h[1])) * h[1] * d[0] + h[0] * h[0] * d[1]) / (h[0] + h[1]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    sub[i] = h[i];
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    sup[i] = h[i - 1];
    rhs[i] = 3.0 * (h[i] * d[i - 1] + h[i - 1] * d[i]);
  }
  const std::size_t m = n - 1;
  sub[m] = h[m - 1] + h[m - 2];
  diag[m] = h[m - 2];
  rhs[m] = (h[m - 1] * h[m - 1] * d[m - 2] + (2.0 * (h[m - 2] + h[m - 1]) + h[m - 1]) * h[m - 2] * d[m - 1]) /
           (h[m - 2] + h[m - 1]);
  // Thomas elimination: the pivots stay positive (the first is h0 + h1 after eliminating row 0 from row 1).
  for (std::size_t i = 1; i < n; ++i) {
    const double f = sub[i] / diag[i - 1];
    diag[i] -= f * sup[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  s[m] = rhs[m] / diag[m];
  for (std::size_t i = m; i-- > 0;) s[i] = (rhs[i] - sup[i] * s[i + 1]) / diag[i];
  return s;
}

struct HermiteValue {
  Vec3 value, rate;
};

// The cubic Hermite of an interval of length h, at u = (t - t0) / h: ends y0, y1 with rates s0, s1.
HermiteValue hermite(const Vec3& y0, const Vec3& y1, const Vec3& s0, const Vec3& s1, double h, double u) {
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d01 = -6 * u2 + 6 * u, d11 = 3 * u2 - 2 * u;
  return {h00 * y0 + (h * h10) * s0 + h01 * y1 + (h * h11) * s1,
          (d00 / h) * y0 + d10 * s0 + (d01 / h) * y1 + d11 * s1};
}

// --- The attitude spline: per interval q(t) = exp(r(t)) q_i, r a cubic Hermite in rotation vectors. ---

// The rotation vector of a unit quaternion (the shorter arc: w >= 0 taken).
Vec3 log_rotation(Quat q) {
  if (q.w < 0.0) q = q * -1.0;
  const Vec3 v = q.vector();
  const double s = norm(v);
  if (s < 1e-12) return (2.0 / q.w) * v;  // 2 atan2(s, w) / s -> 2 / w, error O(s^2)
  return (2.0 * std::atan2(s, q.w) / s) * v;
}

// The left Jacobian of the rotation vector r: omega = J(r) r_dot for R = exp(r) (parent-axes rate).
//   J = I + (1 - cos a) / a^2 [r]x + (a - sin a) / a^3 [r]x^2,  a = |r|.
Mat3 left_jacobian(const Vec3& r) {
  const double a2 = norm2(r), a = std::sqrt(a2);
  double c1, c2;
  if (a < 1e-3) {  // series: the closed forms cancel; truncation below 1e-16 here
    c1 = 0.5 - a2 / 24.0 + a2 * a2 / 720.0;
    c2 = 1.0 / 6.0 - a2 / 120.0 + a2 * a2 / 5040.0;
  } else {
    const double sh = std::sin(0.5 * a);
    c1 = 2.0 * sh * sh / a2;
    c2 = (a - std::sin(a)) / (a2 * a);
  }
  const Mat3 k = Mat3::skew(r);
  return Mat3::identity() + c1 * k + c2 * (k * k);
}

// The rotation of interval j, q[j+1] = exp(step) q[j] by the shorter arc (so a sign flip between rows
// changes nothing), and its mean rate.
Vec3 interval_step(const PoseTable& table, std::size_t j) {
  return log_rotation(normalized(table.attitude[j + 1]) * conjugate(normalized(table.attitude[j])));
}
Vec3 interval_rate(const PoseTable& table, std::size_t j) {
  return interval_step(table, j) / (table.time[j + 1] - table.time[j]);
}

// The angular velocity (parent axes) at row k: the neighbouring intervals' mean rates weighted like the
// slope of the parabola through three rows (Catmull-Rom on uneven spacing), one-sided at the ends; the one
// interval's rate for a two-row table. Local: a row's rate needs its neighbours only.
Vec3 row_omega(const PoseTable& table, std::size_t k) {
  const std::vector<double>& t = table.time;
  const std::size_t n = t.size();
  if (n == 2) return interval_rate(table, 0);
  if (k == 0) {
    const double h0 = t[1] - t[0], h1 = t[2] - t[1];
    return ((2.0 * h0 + h1) * interval_rate(table, 0) - h0 * interval_rate(table, 1)) / (h0 + h1);
  }
  if (k == n - 1) {
    const double h0 = t[k - 1] - t[k - 2], h1 = t[k] - t[k - 1];
    return ((2.0 * h1 + h0) * interval_rate(table, k - 1) - h1 * interval_rate(table, k - 2)) / (h0 + h1);
  }
  const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
  return (h1 * interval_rate(table, k - 1) + h0 * interval_rate(table, k)) / (h0 + h1);
}

BodyKinematics evaluate_table(const PoseTable& table, double t) {
  const std::vector<double>& time = table.time;
  const std::size_t n = time.size();
  if (n < 2 || table.position.size() != n || table.attitude.size() != n)
    throw std::domain_error("pose table: " + check_pose_table(table));
  const double slack = end_slack * (time.back() - time.front());
  if (!(t >= time.front() - slack && t <= time.back() + slack)) {
    std::ostringstream m;
    m.precision(17);
    m << "pose table: time " << t << " is outside the table's " << time.front() << " to " << time.back();
    throw std::domain_error(m.str());
  }
  t = std::clamp(t, time.front(), time.back());
  // The interval [time[i], time[i+1]) holding t; the last row belongs to the last interval's end.
  std::size_t i = std::size_t(std::upper_bound(time.begin(), time.end(), t) - time.begin());
  i = std::min(i == 0 ? 0 : i - 1, n - 2);
  const double h = time[i + 1] - time[i];
  const double u = (t - time[i]) / h;

  const std::vector<Vec3> slopes = spline_slopes(time, table.position);
  const HermiteValue p = hermite(table.position[i], table.position[i + 1], slopes[i], slopes[i + 1], h, u);

  const Quat qi = normalized(table.attitude[i]);
  const Vec3 omega_i = row_omega(table, i), omega_next = row_omega(table, i + 1);
  BodyKinematics k;
  if (t == time[i + 1]) {  // the last row, exactly as given
    k.pose = RigidTransform::from(normalized(table.attitude[i + 1]), table.position[i + 1]);
    k.velocity = slopes[i + 1];
    k.omega = omega_next;
    return k;
  }
  // r(0) = 0 with rate omega_i (J(0) = I); r(h) = step with rate J(step)^-1 omega_{i+1}.
  const Vec3 step = interval_step(table, i);
  const Vec3 end_rate = inverse(left_jacobian(step)) * omega_next;
  const HermiteValue r = hermite(Vec3{}, step, omega_i, end_rate, h, u);
  const Quat q = u == 0.0 ? qi : Quat::from_rotation_vector(r.value) * qi;
  k.pose = RigidTransform::from(q, p.value);
  k.velocity = p.rate;
  k.omega = left_jacobian(r.value) * r.rate;
  return k;
}

}  // namespace

BodyKinematics evaluate(const PoseSource& source, double t) {
  struct Visitor {
    double t;
    BodyKinematics operator()(const FixedPose&) const { return {}; }
    BodyKinematics operator()(const ConstantRateMotion& m) const { return evaluate_constant(m, t); }
    BodyKinematics operator()(const PoseTable& m) const { return evaluate_table(m, t); }
    BodyKinematics operator()(const OscillationMotion& m) const { return evaluate_oscillation(m, t); }
  };
  return std::visit(Visitor{t}, source);
}

TimeRange time_range(const PoseSource& source) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (const PoseTable* table = std::get_if<PoseTable>(&source))
    if (!table->time.empty()) return {table->time.front(), table->time.back()};
  return {-inf, inf};
}

std::string check_pose_table(const PoseTable& table) {
  const std::size_t n = table.time.size();
  std::ostringstream m;
  m.precision(10);
  if (table.position.size() != n || table.attitude.size() != n) {
    m << "the table has " << n << " times, " << table.position.size() << " positions and "
      << table.attitude.size() << " attitudes; expected one of each per row";
    return m.str();
  }
  if (n < 2) {
    m << "the table has " << n << " row" << (n == 1 ? "" : "s") << "; expected at least 2 (a pose history)";
    return m.str();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t row = i + 1;
    if (!std::isfinite(table.time[i])) {
      m << "row " << row << ": time " << table.time[i] << "; expected a finite number";
      return m.str();
    }
    if (i > 0 && !(table.time[i] > table.time[i - 1])) {
      m << "row " << row << ": time " << table.time[i] << " is not after row " << row - 1 << "'s "
        << table.time[i - 1] << "; expected strictly increasing times";
      return m.str();
    }
    const Vec3& p = table.position[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      m << "row " << row << ": position (" << p.x << ", " << p.y << ", " << p.z
        << "); expected finite coordinates";
      return m.str();
    }
    const double qn = norm(table.attitude[i]);
    if (!(std::abs(qn - 1.0) <= 1e-6)) {
      m << "row " << row << ": attitude quaternion of norm " << qn
        << "; expected a unit quaternion (norm 1 within 1e-6)";
      return m.str();
    }
  }
  return {};
}

}  // namespace freeflight::motion
