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
// The run splits its steps at end_time, so the end check after the piece that ends there must see the end
// within round-off of t - release_time.
double time_slack(double end_time) { return 1e-12 * std::max(1.0, std::abs(end_time)); }

Vec3 point_inertial(const Ejector& e, const RigidBodyState& s, const Vec3& cg_body) {
  return s.position + rotate(normalized(s.attitude), e.point - cg_body);
}
}  // namespace

EjectorState start_ejector(const Ejector& e, const RigidBodyState& s, const Vec3& cg_body) {
  EjectorState es{true, point_inertial(e, s, cg_body), rotate(normalized(s.attitude), e.direction), -1};
  begin_ejector_piece(e, es, s, cg_body, 0.0);
  return es;
}

double ejector_stroke(const Ejector& e, const EjectorState& es, const RigidBodyState& s,
                      const Vec3& cg_body) {
  return dot(point_inertial(e, s, cg_body) - es.point_at_release, es.direction_at_release);
}

int ejector_segment(const Ejector& e, double x) {
  const auto& a = e.abscissa;
  return static_cast<int>(std::upper_bound(a.begin(), a.end(), x) - a.begin()) - 1;
}

double ejector_segment_force(const Ejector& e, int segment, double x) {
  const auto& a = e.abscissa;
  const int n = static_cast<int>(a.size());
  if (segment < 0 || segment >= n) return 0.0;
  if (segment == n - 1) return n == 1 && x == a.front() ? e.force.front() : 0.0;
  const std::size_t lo = std::size_t(segment), hi = lo + 1;
  return e.force[lo] + (x - a[lo]) / (a[hi] - a[lo]) * (e.force[hi] - e.force[lo]);
}

namespace {
std::vector<double> finite_sorted(std::vector<double> v) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}
double table_variable(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                      double time_since_release) {
  return e.table == EjectorTable::force_vs_stroke ? ejector_stroke(e, es, s, cg_body) : time_since_release;
}
}  // namespace

std::vector<double> ejector_time_breaks(const Ejector& e) {
  std::vector<double> t = {e.end_time};
  if (e.table == EjectorTable::force_vs_time) t.insert(t.end(), e.abscissa.begin(), e.abscissa.end());
  return finite_sorted(t);
}

std::vector<double> ejector_stroke_levels(const Ejector& e) {
  std::vector<double> x = {e.stroke_length};
  if (e.table == EjectorTable::force_vs_stroke) x.insert(x.end(), e.abscissa.begin(), e.abscissa.end());
  return finite_sorted(x);
}

void begin_ejector_piece(const Ejector& e, EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                         double piece_mid_time) {
  es.segment = ejector_segment(e, table_variable(e, es, s, cg_body, piece_mid_time));
}

double ejector_force(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                     double time_since_release) {
  if (!es.active) return 0.0;
  return ejector_segment_force(e, es.segment, table_variable(e, es, s, cg_body, time_since_release));
}

Loads ejector_loads(const Ejector& e, const EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                    double time_since_release) {
  if (!es.active) return {};
  const Quat q = normalized(s.attitude);
  const Vec3 f = rotate(q, e.direction) * ejector_force(e, es, s, cg_body, time_since_release);
  return {f, cross(rotate(q, e.point - cg_body), f)};
}

void update_ejector(const Ejector& e, EjectorState& es, const RigidBodyState& s, const Vec3& cg_body,
                    double time_since_release) {
  if (!es.active) return;
  if (time_since_release >= e.end_time - time_slack(e.end_time) ||
      ejector_stroke(e, es, s, cg_body) >= e.stroke_length)
    es.active = false;
  begin_ejector_piece(e, es, s, cg_body, time_since_release);
}

}  // namespace freeflight::motion
