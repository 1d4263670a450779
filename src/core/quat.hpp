#pragma once
// Unit quaternion, scalar first, rotating body (child) vectors into the parent frame:
// v_parent = q (0, v_body) q*. Composition: q_a_c = q_a_b * q_b_c.

#include <cmath>

#include "core/mat3.hpp"

namespace freeflight {

struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;

  static constexpr Quat identity() { return {}; }
  // Rotation by `angle` (right hand) about the unit vector `axis`.
  static Quat from_axis_angle(const Vec3& axis, double angle) {
    const Vec3 n = normalized(axis);
    const double s = std::sin(0.5 * angle);
    return {std::cos(0.5 * angle), s * n.x, s * n.y, s * n.z};
  }
  // The rotation vector form: direction = axis, length = angle.
  static Quat from_rotation_vector(const Vec3& v) {
    const double angle = norm(v);
    if (angle < 1e-300) return identity();
    return from_axis_angle(v / angle, angle);
  }
  static Quat from_matrix(const Mat3& r);  // Shepperd's method; r must be a rotation

  constexpr Vec3 vector() const { return {x, y, z}; }
  friend constexpr bool operator==(const Quat&, const Quat&) = default;
};

constexpr Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
constexpr Quat operator*(const Quat& a, double s) { return {a.w * s, a.x * s, a.y * s, a.z * s}; }
constexpr Quat operator+(const Quat& a, const Quat& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Quat conjugate(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }
constexpr double norm2(const Quat& q) { return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z; }
inline double norm(const Quat& q) { return std::sqrt(norm2(q)); }
inline Quat normalized(const Quat& q) { return q * (1.0 / norm(q)); }

// v_parent for a body vector v.
constexpr Vec3 rotate(const Quat& q, const Vec3& v) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = vector part; valid for unit q.
  const Vec3 u = q.vector();
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
constexpr Vec3 rotate_inverse(const Quat& q, const Vec3& v) { return rotate(conjugate(q), v); }

// The rotation matrix R with v_parent = R v_body.
constexpr Mat3 to_matrix(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return Mat3{{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
               {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
               {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

// dq/dt for body angular velocity omega (body axes): q_dot = 1/2 q (0, omega) (DESIGN.md "(6+)DOF").
constexpr Quat quat_derivative(const Quat& q, const Vec3& omega_body) {
  return (q * Quat{0.0, omega_body.x, omega_body.y, omega_body.z}) * 0.5;
}

}  // namespace freeflight
