#pragma once
// Euler angles in the aerospace 3-2-1 sequence: yaw psi about z, then pitch theta about the new y, then
// roll phi about the new x. Body -> parent rotation R = Rz(psi) Ry(theta) Rx(phi). Radians.

#include "core/mat3.hpp"
#include "core/quat.hpp"

namespace freeflight {

struct Euler321 {
  double yaw = 0.0, pitch = 0.0, roll = 0.0;
};

Mat3 to_matrix(const Euler321& e);
Quat to_quat(const Euler321& e);
// Pitch in [-pi/2, pi/2], yaw and roll in (-pi, pi]. Within 1e-10 rad of +-90 deg pitch only yaw -+ roll is
// defined; roll is then reported as 0.
Euler321 euler321_from_matrix(const Mat3& r);
Euler321 euler321_from_quat(const Quat& q);

}  // namespace freeflight
