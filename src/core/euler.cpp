#include "core/euler.hpp"

#include <cmath>

namespace freeflight {

Mat3 to_matrix(const Euler321& e) {
  const double cps = std::cos(e.yaw), sps = std::sin(e.yaw);
  const double cth = std::cos(e.pitch), sth = std::sin(e.pitch);
  const double cph = std::cos(e.roll), sph = std::sin(e.roll);
  return Mat3{{{cth * cps, sph * sth * cps - cph * sps, cph * sth * cps + sph * sps},
               {cth * sps, sph * sth * sps + cph * cps, cph * sth * sps - sph * cps},
               {-sth, sph * cth, cph * cth}}};
}

Quat to_quat(const Euler321& e) {
  const Quat qz{std::cos(0.5 * e.yaw), 0, 0, std::sin(0.5 * e.yaw)};
  const Quat qy{std::cos(0.5 * e.pitch), 0, std::sin(0.5 * e.pitch), 0};
  const Quat qx{std::cos(0.5 * e.roll), std::sin(0.5 * e.roll), 0, 0};
  return qz * qy * qx;
}

Euler321 euler321_from_matrix(const Mat3& r) {
  // atan2 of -R31 against |cos(theta)| keeps pitch accurate right up to +-90 deg, where asin loses
  // half the digits.
  const double c = std::hypot(r(2, 1), r(2, 2));
  Euler321 e;
  e.pitch = std::atan2(-r(2, 0), c);
  // Below |cos(theta)| = 1e-10 yaw and roll separately carry errors of 1e-16/c > 1e-6 rad; there the
  // gimbal-lock form, exact to O(c), is the better answer.
  if (c > 1e-10) {
    e.yaw = std::atan2(r(1, 0), r(0, 0));
    e.roll = std::atan2(r(2, 1), r(2, 2));
  } else {
    // Gimbal lock: R12 = -sin(psi -+ phi) ... take roll = 0.
    e.roll = 0.0;
    e.yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return e;
}

Euler321 euler321_from_quat(const Quat& q) { return euler321_from_matrix(to_matrix(q)); }

}  // namespace freeflight
