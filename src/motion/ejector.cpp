#include "motion/ejector.hpp"

#include <algorithm>
#include <cmath>

namespace freeflight::motion {

double ejector_table_force(const Ejector& e, double x) {
  const auto& a = e.abscissa;
  if (a.empty() || x < a.front() || x > a.back()) return 0.0;
  if (a.size() == 1) return e.force.front();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), x) - a.begin());
  const std::size_t hi = std::min(i, a.size() - 1), lo = hi - 1;
  const double f = (x - a[lo]) / (a[hi] - a[lo]);
  return e.force[lo] + f * (e.force[hi] - e.force[lo]);
}

namespace {
// The run splits its steps at end_time, so a stage evaluated at the end of the last piece must still see the
// force (the left limit), and the end check after that piece must see the end: both within round-off of
// t - release_time.
double time_slack(double end_time) { return 1e-12 * std::max(1.0, std::abs(end_time)); }

Vec3 point_inertial(const Ejector& e, const RigidBodyState& s, const Vec3& cg_body) {
  return s.position + rotate(normalized(s.attitude), e.point - cg_body);
}
}  // namespace

EjectorState start_ejector(const Ejector& e, const RigidBodyState& s, const Vec3& cg_body) {
  return {true, point_inertial(e, s, cg_body), rotate(normalized(s.attitude), e.direction)};
}

double ejector_stroke(const Ejector& e, const EjectorState& es, const RigidBodyState& s,
                      const Vec3& cg_body) {
  return dot(point_inertial(e, s, cg_body) - es.point_at_release, es.direction_at_release);
}

Loads ejector_loads(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                    double time_since_release) {
  if (!es.active || time_since_release > e.end_time + time_slack(e.end_time)) return {};
  const double x =
      e.table == EjectorTable::force_vs_stroke ? ejector_stroke(e, es, s, cg_body) : time_since_release;
  if (x >= e.stroke_length && e.table == EjectorTable::force_vs_stroke) return {};
  const Quat q = normalized(s.attitude);
  const Vec3 f = rotate(q, e.direction) * ejector_table_force(e, x);
  return {f, cross(rotate(q, e.point - cg_body), f)};
}

void update_ejector(const Ejector& e, EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                    double time_since_release) {
  if (!es.active) return;
  if (time_since_release >= e.end_time - time_slack(e.end_time) ||
      ejector_stroke(e, es, s, cg_body) >= e.stroke_length)
    es.active = false;
}

}  // namespace freeflight::motion
