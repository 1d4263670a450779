#pragma once
// The fixed map between the CFD axes (x downstream, y up, z out of the left wing) and the G&C axes
// (x forward, y right, z down), DESIGN.md "Conventions". It is a rotation (det +1), symmetric and its own
// inverse, and serves both for inertial axes and for body axes: a body whose grid has x aft, y up, z left
// has G&C body axes x_gc = M x_cfd.

#include "core/mat3.hpp"

namespace freeflight {

inline constexpr Mat3 cfd_to_gandc{{{-1, 0, 0}, {0, 0, -1}, {0, -1, 0}}};

constexpr Vec3 to_gandc(const Vec3& v_cfd) { return cfd_to_gandc * v_cfd; }
constexpr Vec3 from_gandc(const Vec3& v_gc) { return cfd_to_gandc * v_gc; }

}  // namespace freeflight
