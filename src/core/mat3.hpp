#pragma once
// A 3x3 matrix, row-major storage, acting on column vectors: y = A x.

#include "core/vec3.hpp"

namespace freeflight {

struct Mat3 {
  double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};

  static constexpr Mat3 identity() { return Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }
  static constexpr Mat3 diagonal(double d0, double d1, double d2) {
    return Mat3{{{d0, 0, 0}, {0, d1, 0}, {0, 0, d2}}};
  }
  static constexpr Mat3 from_columns(const Vec3& c0, const Vec3& c1, const Vec3& c2) {
    return Mat3{{{c0.x, c1.x, c2.x}, {c0.y, c1.y, c2.y}, {c0.z, c1.z, c2.z}}};
  }
  static constexpr Mat3 from_rows(const Vec3& r0, const Vec3& r1, const Vec3& r2) {
    return Mat3{{{r0.x, r0.y, r0.z}, {r1.x, r1.y, r1.z}, {r2.x, r2.y, r2.z}}};
  }
  // The matrix of v x (.), so that skew(v) * w == cross(v, w).
  static constexpr Mat3 skew(const Vec3& v) { return Mat3{{{0, -v.z, v.y}, {v.z, 0, -v.x}, {-v.y, v.x, 0}}}; }

  constexpr double& operator()(int r, int c) { return a[r][c]; }
  constexpr double operator()(int r, int c) const { return a[r][c]; }
  constexpr Vec3 row(int r) const { return {a[r][0], a[r][1], a[r][2]}; }
  constexpr Vec3 column(int c) const { return {a[0][c], a[1][c], a[2][c]}; }
  friend constexpr bool operator==(const Mat3&, const Mat3&) = default;
};

constexpr Mat3 operator+(const Mat3& x, const Mat3& y) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = x.a[i][j] + y.a[i][j];
  return r;
}
constexpr Mat3 operator-(const Mat3& x, const Mat3& y) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = x.a[i][j] - y.a[i][j];
  return r;
}
constexpr Mat3 operator*(const Mat3& x, double s) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = x.a[i][j] * s;
  return r;
}
constexpr Mat3 operator*(double s, const Mat3& x) { return x * s; }
constexpr Mat3 operator*(const Mat3& x, const Mat3& y) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.a[i][j] = x.a[i][0] * y.a[0][j] + x.a[i][1] * y.a[1][j] + x.a[i][2] * y.a[2][j];
  return r;
}
constexpr Vec3 operator*(const Mat3& m, const Vec3& v) {
  return {m.a[0][0] * v.x + m.a[0][1] * v.y + m.a[0][2] * v.z,
          m.a[1][0] * v.x + m.a[1][1] * v.y + m.a[1][2] * v.z,
          m.a[2][0] * v.x + m.a[2][1] * v.y + m.a[2][2] * v.z};
}

constexpr Mat3 transpose(const Mat3& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = m.a[j][i];
  return r;
}
constexpr double trace(const Mat3& m) { return m.a[0][0] + m.a[1][1] + m.a[2][2]; }
constexpr double determinant(const Mat3& m) { return dot(m.row(0), cross(m.row(1), m.row(2))); }
// Inverse by the adjugate; the caller guarantees a non-singular matrix.
constexpr Mat3 inverse(const Mat3& m) {
  const Vec3 r0 = m.row(0), r1 = m.row(1), r2 = m.row(2);
  const Vec3 c0 = cross(r1, r2), c1 = cross(r2, r0), c2 = cross(r0, r1);
  const double inv_det = 1.0 / dot(r0, c0);
  return Mat3::from_columns(c0, c1, c2) * inv_det;
}
// The outer product a b^T.
constexpr Mat3 outer(const Vec3& a, const Vec3& b) { return Mat3::from_rows(a.x * b, a.y * b, a.z * b); }

}  // namespace freeflight
