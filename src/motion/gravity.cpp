#include "motion/gravity.hpp"

namespace freeflight::motion {

double Gravity::magnitude(double altitude) const {
  switch (model) {
    case GravityModel::constant:
      return g0;
    case GravityModel::inverse_square: {
      const double r = planet_radius + altitude;
      return mu / (r * r);
    }
  }
  return g0;  // unreachable: every enumerator is handled above
}

Gravity inverse_square_matching_g0(double g0, double planet_radius) {
  Gravity g;
  g.model = GravityModel::inverse_square;
  g.g0 = g0;
  g.planet_radius = planet_radius;
  g.mu = g0 * planet_radius * planet_radius;
  return g;
}

}  // namespace freeflight::motion
