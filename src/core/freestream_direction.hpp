#pragma once
// The free stream's direction in the CFD axes (x downstream, y up, z out of the left wing; DESIGN.md
// "Conventions") from angle of attack alpha and sideslip beta, as docs/case-reference.md states it: alpha
// turns the stream from +x towards +y, beta turns it towards +z (the wind comes from the right wing). The
// one definition for the flow solver and the trajectory code.

#include <cmath>

#include "core/vec3.hpp"

namespace freeflight {

inline Vec3 freestream_direction(double alpha, double beta) {
  return {std::cos(alpha) * std::cos(beta), std::sin(alpha) * std::cos(beta), std::sin(beta)};
}

}  // namespace freeflight
