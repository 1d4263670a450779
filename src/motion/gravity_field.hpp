#pragma once
// Gravity as the integrator sees it: a function of the inertial position, re-evaluated at every Runge-Kutta
// stage (thesis §2.3.4). Altitude = release altitude + (y - y at release) (DESIGN.md "Conventions").

#include "core/vec3.hpp"
#include "motion/gravity.hpp"

namespace freeflight::motion {

struct GravityField {
  Gravity gravity;                // model; points along -y
  double release_altitude = 0.0;  // m, geometric altitude of the main body's CG at release
  double release_y = 0.0;         // m, y of that CG in the inertial frame at release

  double altitude(const Vec3& position_inertial) const {
    return release_altitude + (position_inertial.y - release_y);
  }
  Vec3 acceleration(const Vec3& position_inertial) const {
    return gravity.acceleration(altitude(position_inertial));
  }
};

}  // namespace freeflight::motion
