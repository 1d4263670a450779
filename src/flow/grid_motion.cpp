#include "flow/grid_motion.hpp"

#include <cmath>
#include <stdexcept>

namespace freeflight::flow {

Mat3 rotation_matrix(const Vec3& omega, double t) {
  const double rate = norm(omega);
  if (rate == 0.0 || t == 0.0) return Mat3::identity();
  const Vec3 axis = omega / rate;
  const double th = rate * t;
  const Mat3 k = Mat3::skew(axis);
  return Mat3::identity() + std::sin(th) * k + (1.0 - std::cos(th)) * (k * k);
}

Vec3 face_moment(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& v3) {
  // Gauss-Legendre points of [0, 1]: 1/2 -+ 1/(2 sqrt 3), weights 1/2 each (1/4 per point in 2-D).
  const double g = 0.5 / std::sqrt(3.0);
  const double pts[2] = {0.5 - g, 0.5 + g};
  Vec3 m{};
  for (double s : pts)
    for (double t : pts) {
      const Vec3 x = (1 - s) * (1 - t) * v0 + s * (1 - t) * v1 + s * t * v2 + (1 - s) * t * v3;
      const Vec3 xs = (1 - t) * (v1 - v0) + t * (v2 - v3);
      const Vec3 xt = (1 - s) * (v3 - v0) + s * (v2 - v1);
      m += 0.25 * cross(x, cross(xs, xt));
    }
  return m;
}

namespace {
constexpr std::array<int, 3> unit(int d) { return {d == 0 ? 1 : 0, d == 1 ? 1 : 0, d == 2 ? 1 : 0}; }
Vec3 vtx(const GhostedArray<double>& x, int i, int j, int k) {
  return {x(i, j, k, 0), x(i, j, k, 1), x(i, j, k, 2)};
}
}  // namespace

GridPose pose_of(const GridMotion& motion, double t) {
  GridPose p;
  p.pose = RigidTransform::rotation_about(rotation_matrix(motion.omega, t), motion.point);
  p.omega = motion.omega;
  // velocity + omega x (x - pose.t) == motion.velocity + omega x (x - point) for every x.
  p.velocity = motion.velocity + cross(motion.omega, p.pose.t - motion.point);
  return p;
}

void place_vertices(const RigidTransform& pose, const GhostedArray<double>& vertices0,
                    GhostedArray<double>& vertices) {
  const std::int64_t n = vertices.layout().stride_comp();
  const double* x0 = vertices0.storage().data();
  double* xv = vertices.storage().data();
  for (std::int64_t m = 0; m < n; ++m) {
    const Vec3 v = pose.apply(Vec3{x0[m], x0[m + n], x0[m + 2 * n]});
    xv[m] = v.x;
    xv[m + n] = v.y;
    xv[m + 2 * n] = v.z;
  }
}

RigidReference rigid_reference(const GhostedArray<double>& xv, const grid::BlockMetrics& metrics0) {
  RigidReference r;
  r.metrics = metrics0;
  for (int d = 0; d < 3; ++d) {
    const auto e1 = unit((d + 1) % 3);
    const auto e2 = unit((d + 2) % 3);
    GhostedArray<double>& m = r.face_moment[std::size_t(d)];
    m = GhostedArray<double>(metrics0.face_area[std::size_t(d)].layout().n,
                             metrics0.face_area[std::size_t(d)].layout().ghosts, 3, 0.0);
    // Every face of the layout, ghosts included, has its four vertices (the vertex array reaches n + 2).
    for_each_index(m.layout().with_ghosts(), [&](int i, int j, int k) {
      const Vec3 f = face_moment(vtx(xv, i, j, k), vtx(xv, i + e1[0], j + e1[1], k + e1[2]),
                                 vtx(xv, i + e1[0] + e2[0], j + e1[1] + e2[1], k + e1[2] + e2[2]),
                                 vtx(xv, i + e2[0], j + e2[1], k + e2[2]));
      m(i, j, k, 0) = f.x;
      m(i, j, k, 1) = f.y;
      m(i, j, k, 2) = f.z;
    });
  }
  return r;
}

void compute_grid_speeds(const GridPose& p, const grid::BlockMetrics& metrics,
                         const RigidReference* reference, std::array<GhostedArray<double>, 3>& gflux,
                         GhostedArray<double>& xt_cell) {
  // A block that does not rotate has no moment term (and evaluates none).
  const bool rot = p.omega.x != 0.0 || p.omega.y != 0.0 || p.omega.z != 0.0;
  if (rot && !reference)
    throw std::invalid_argument("compute_grid_speeds: a rotating block needs its reference");
  const Vec3 omega0 = transpose(p.pose.R) * p.omega;  // omega in the reference frame
  for (int d = 0; d < 3; ++d) {
    const std::int64_t n = gflux[d].layout().stride_comp();
    const double* s = metrics.face_area[d].storage().data();
    double* g = gflux[d].storage().data();
    if (!rot) {
      for (std::int64_t q = 0; q < n; ++q)
        g[q] = p.velocity.x * s[q] + p.velocity.y * s[q + n] + p.velocity.z * s[q + 2 * n];
      continue;
    }
    const double* m = reference->face_moment[d].storage().data();
    for (std::int64_t q = 0; q < n; ++q)
      g[q] = (p.velocity.x * s[q] + p.velocity.y * s[q + n] + p.velocity.z * s[q + 2 * n]) +
             (omega0.x * m[q] + omega0.y * m[q + n] + omega0.z * m[q + 2 * n]);
  }
  for_each_index(xt_cell.layout().with_ghosts(), [&](int i, int j, int k) {
    const Vec3 v = p.velocity_at(metrics.centroid(i, j, k));
    xt_cell(i, j, k, 0) = v.x;
    xt_cell(i, j, k, 1) = v.y;
    xt_cell(i, j, k, 2) = v.z;
  });
}

}  // namespace freeflight::flow
