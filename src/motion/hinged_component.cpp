#include "motion/hinged_component.hpp"

#include <cmath>

namespace freeflight::motion {

namespace {
// Rodrigues: R = cos a 1 + sin a [n]x + (1 - cos a) n n^T for a unit axis n.
Mat3 axis_rotation(const Vec3& n, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Mat3::identity() * c + Mat3::skew(n) * s + outer(n, n) * (1.0 - c);
}
}  // namespace

RigidTransform hinge_transform(const HingedComponent& c, double angle) {
  return RigidTransform::rotation_about(axis_rotation(c.hinge_axis, angle), c.hinge_point);
}

RigidTransform component_to_main(const HingedComponent& c, double angle) {
  return hinge_transform(c, angle) * c.mount;
}

double free_hinge_moment(const FreeHinge& h, double angle, double rate) {
  double q = -h.spring_stiffness * (angle - h.spring_rest_angle) - h.damping * rate;
  if (h.has_stops) {
    if (angle < h.min_angle) q -= h.stop_stiffness * (angle - h.min_angle) + h.stop_damping * rate;
    if (angle > h.max_angle) q -= h.stop_stiffness * (angle - h.max_angle) + h.stop_damping * rate;
  }
  return q;
}

}  // namespace freeflight::motion
