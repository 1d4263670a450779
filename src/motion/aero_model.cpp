#include "motion/aero_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/frames.hpp"

namespace freeflight::motion {

namespace {

void check_breakpoints(const std::vector<double>& x, const char* what, bool allow_empty) {
  if (x.empty() && !allow_empty)
    throw std::invalid_argument(std::string("aero table: no ") + what + " breakpoints");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) throw std::invalid_argument(std::string("aero table: non-finite ") + what);
    if (i > 0 && !(x[i] > x[i - 1]))
      throw std::invalid_argument(std::string("aero table: ") + what +
                                  " breakpoints not strictly increasing");
  }
}

// The interval [i, i+1] of `x` holding `v` and the weight of x[i+1], clamped: v below x[0] gives (0, 0),
// above x.back() gives the last point with weight 1 (or weight 0 on a single breakpoint).
struct Bracket {
  std::size_t i = 0;
  double f = 0.0;
};

Bracket bracket(const std::vector<double>& x, double v) {
  const std::size_t n = x.size();
  if (n == 1 || !(v > x.front())) return {0, 0.0};  // also catches NaN: clamp to the first point
  if (v >= x.back()) return {n - 2, 1.0};
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  const std::size_t lo = hi - 1;
  return {lo, (v - x[lo]) / (x[hi] - x[lo])};
}

AeroCoefficients lerp(const AeroCoefficients& a, const AeroCoefficients& b, double f) {
  const double g = 1.0 - f;
  return {g * a.CA + f * b.CA, g * a.CN + f * b.CN, g * a.CY + f * b.CY,
          g * a.Cl + f * b.Cl, g * a.Cm + f * b.Cm, g * a.Cn + f * b.Cn};
}

}  // namespace

void validate(const AeroTable& t) {
  check_breakpoints(t.mach, "Mach", false);
  check_breakpoints(t.alpha_total, "total angle of attack", false);
  if (t.coefficients.size() != t.mach.size() * t.alpha_total.size())
    throw std::invalid_argument("aero table: " + std::to_string(t.coefficients.size()) +
                                " coefficient sets for a grid of " + std::to_string(t.mach.size()) + " x " +
                                std::to_string(t.alpha_total.size()));
  for (const AeroCoefficients& c : t.coefficients)
    for (double v : {c.CA, c.CN, c.CY, c.Cl, c.Cm, c.Cn})
      if (!std::isfinite(v)) throw std::invalid_argument("aero table: non-finite coefficient");
  check_breakpoints(t.damping_mach, "damping Mach", true);
  if (t.damping.size() != t.damping_mach.size())
    throw std::invalid_argument("aero table: damping rows do not match damping Mach breakpoints");
  for (const AeroDamping& d : t.damping)
    for (double v : {d.Clp, d.Cmq, d.Cnr})
      if (!std::isfinite(v)) throw std::invalid_argument("aero table: non-finite damping derivative");
}

AeroCoefficients interpolate(const AeroTable& t, double mach, double alpha_total) {
  const Bracket m = bracket(t.mach, mach);
  const Bracket a = bracket(t.alpha_total, alpha_total);
  const std::size_t m1 = t.mach.size() > 1 ? m.i + 1 : m.i;
  const std::size_t a1 = t.alpha_total.size() > 1 ? a.i + 1 : a.i;
  const AeroCoefficients lo = lerp(t.at(m.i, a.i), t.at(m.i, a1), a.f);
  const AeroCoefficients hi = lerp(t.at(m1, a.i), t.at(m1, a1), a.f);
  return lerp(lo, hi, m.f);
}

AeroDamping interpolate_damping(const AeroTable& t, double mach) {
  if (t.damping_mach.empty()) return {};
  const Bracket m = bracket(t.damping_mach, mach);
  const std::size_t m1 = t.damping_mach.size() > 1 ? m.i + 1 : m.i;
  const AeroDamping& a = t.damping[m.i];
  const AeroDamping& b = t.damping[m1];
  const double g = 1.0 - m.f;
  return {g * a.Clp + m.f * b.Clp, g * a.Cmq + m.f * b.Cmq, g * a.Cnr + m.f * b.Cnr};
}

AeroLoads aero_loads(const AeroTable& table, const AeroReference& ref, const AeroInput& in) {
  AeroLoads out;
  // Wind relative to the air mass: the body's velocity through the air, in G&C body axes.
  const Vec3 v_rel_inertial = in.cg_velocity_inertial - in.air_velocity_inertial;
  const Vec3 vb = to_gandc(rotate_inverse(in.attitude, v_rel_inertial));
  const double speed = norm(vb);
  out.air_velocity_gandc = vb;
  out.airspeed = speed;
  out.mach = speed / in.air.speed_of_sound;
  out.dynamic_pressure = 0.5 * in.air.density * speed * speed;
  if (speed < aero_min_airspeed) return out;

  const double crossflow = std::hypot(vb.y, vb.z);
  out.alpha_total = std::atan2(crossflow, vb.x);
  out.aero_roll = std::atan2(vb.y, vb.z);
  out.alpha = std::atan2(vb.z, vb.x);
  out.beta = std::asin(std::clamp(vb.y / speed, -1.0, 1.0));

  const AeroCoefficients c = interpolate(table, out.mach, out.alpha_total);
  const AeroDamping d = interpolate_damping(table, out.mach);

  // Aeroballistic axes in body axes (see the header).
  const double s = std::sin(out.aero_roll), co = std::cos(out.aero_roll);
  const Vec3 ex{1.0, 0.0, 0.0}, ey{0.0, co, -s}, ez{0.0, s, co};
  const double qs = out.dynamic_pressure * ref.area;
  const double qsl = qs * ref.length;
  const Vec3 omega = to_gandc(in.omega_body);
  const double rate_scale = ref.length / (2.0 * speed);

  const Vec3 force = qs * (-c.CA * ex + c.CY * ey - c.CN * ez);
  Vec3 moment_ref = qsl * (c.Cl * ex + c.Cm * ey + c.Cn * ez);
  moment_ref += qsl * rate_scale * Vec3{d.Clp * omega.x, d.Cmq * omega.y, d.Cnr * omega.z};

  // Transfer from the moment reference point to the CG: M_cg = M_ref + (r_ref - r_cg) x F.
  const Vec3 arm = to_gandc(ref.moment_reference_body - in.cg_body);
  const Vec3 moment_cg = moment_ref + cross(arm, force);

  out.force_gandc = force;
  out.moment_gandc = moment_cg;
  out.force_inertial = rotate(in.attitude, from_gandc(force));
  out.moment_inertial = rotate(in.attitude, from_gandc(moment_cg));
  return out;
}

}  // namespace freeflight::motion
