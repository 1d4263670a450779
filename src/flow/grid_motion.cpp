#include "flow/grid_motion.hpp"

#include <cmath>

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

void compute_grid_speeds(const GridPose& p, const GhostedArray<double>& xv, const grid::BlockMetrics& metrics,
                         std::array<GhostedArray<double>, 3>& gflux, GhostedArray<double>& xt_cell) {
  // A block that does not rotate has no moment term (and, like the legacy path, evaluates none).
  const bool rot = p.omega.x != 0.0 || p.omega.y != 0.0 || p.omega.z != 0.0;
  const Vec3 wxt = cross(p.omega, p.pose.t);
  for (int d = 0; d < 3; ++d) {
    const auto e1 = unit((d + 1) % 3);
    const auto e2 = unit((d + 2) % 3);
    GhostedArray<double>& g = gflux[d];
    const auto& s = metrics.face_area[d];
    // Every face of the layout, ghosts included, has its four vertices (the vertex array reaches n + 2).
    for_each_index(g.layout().with_ghosts(), [&](int i, int j, int k) {
      const Vec3 sv{s(i, j, k, 0), s(i, j, k, 1), s(i, j, k, 2)};
      double flux = dot(p.velocity, sv);
      if (rot) {
        const Vec3 m = face_moment(vtx(xv, i, j, k), vtx(xv, i + e1[0], j + e1[1], k + e1[2]),
                                   vtx(xv, i + e1[0] + e2[0], j + e1[1] + e2[1], k + e1[2] + e2[2]),
                                   vtx(xv, i + e2[0], j + e2[1], k + e2[2]));
        flux += dot(p.omega, m) - dot(wxt, sv);
      }
      g(i, j, k) = flux;
    });
  }
  for_each_index(xt_cell.layout().with_ghosts(), [&](int i, int j, int k) {
    const Vec3 v = p.velocity_at(metrics.centroid(i, j, k));
    xt_cell(i, j, k, 0) = v.x;
    xt_cell(i, j, k, 1) = v.y;
    xt_cell(i, j, k, 2) = v.z;
  });
}

}  // namespace freeflight::flow
