#pragma once
// The one transform type (DESIGN.md "Transforms"): child -> parent, x_parent = R x_child + t.

#include "core/mat3.hpp"
#include "core/quat.hpp"

namespace freeflight {

struct RigidTransform {
  Mat3 R = Mat3::identity();
  Vec3 t{};

  static constexpr RigidTransform identity() { return {}; }
  static constexpr RigidTransform translation(const Vec3& t) { return {Mat3::identity(), t}; }
  static constexpr RigidTransform rotation(const Mat3& R) { return {R, {}}; }
  static constexpr RigidTransform from(const Quat& q, const Vec3& t) { return {to_matrix(q), t}; }
  // Rotation R about the axis through `point` (fixed point of the map).
  static constexpr RigidTransform rotation_about(const Mat3& R, const Vec3& point) {
    return {R, point - R * point};
  }

  constexpr Vec3 apply(const Vec3& x) const { return R * x + t; }     // a point
  constexpr Vec3 apply_vector(const Vec3& v) const { return R * v; }  // a direction, no translation
};

// (a * b) maps b's child into a's parent: first b, then a.
constexpr RigidTransform operator*(const RigidTransform& a, const RigidTransform& b) {
  return {a.R * b.R, a.R * b.t + a.t};
}
constexpr RigidTransform inverse(const RigidTransform& x) {
  const Mat3 rt = transpose(x.R);
  return {rt, -(rt * x.t)};
}

// Equal bit for bit (a grid that did not move keeps what was computed at its pose).
constexpr bool same_bits(const RigidTransform& a, const RigidTransform& b) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (a.R(r, c) != b.R(r, c)) return false;
  return a.t.x == b.t.x && a.t.y == b.t.y && a.t.z == b.t.z;
}

}  // namespace freeflight
