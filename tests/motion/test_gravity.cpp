#include <gtest/gtest.h>

#include "motion/atmosphere.hpp"
#include "motion/gravity.hpp"

using namespace freeflight;
using namespace freeflight::motion;

TEST(Gravity, ConstantIsStandardValueDownwardEverywhere) {
  const Gravity g;  // the default model
  EXPECT_EQ(g.model, GravityModel::constant);
  for (double h : {-1000.0, 0.0, 10000.0, 1e6}) {
    const Vec3 a = g.acceleration(h);
    EXPECT_EQ(a.x, 0.0);
    EXPECT_EQ(a.y, -9.80665);  // inertial y is up (DESIGN.md), so gravity is -y; exact by definition
    EXPECT_EQ(a.z, 0.0);
  }
}

TEST(Gravity, InverseSquareFollowsMuOverRSquared) {
  Gravity g;
  g.model = GravityModel::inverse_square;
  g.mu = 3.986004418e14;
  g.planet_radius = 6371000.0;
  // A couple of flops each: 1e-15 relative is a few ulps.
  EXPECT_NEAR(g.magnitude(0.0), 3.986004418e14 / (6371000.0 * 6371000.0), 1e-15 * 9.8);
  // Doubling the distance from the centre quarters g.
  EXPECT_NEAR(g.magnitude(6371000.0) / g.magnitude(0.0), 0.25, 1e-15);
  EXPECT_LT(g.acceleration(10000.0).y, 0.0);
  EXPECT_GT(g.magnitude(10000.0), g.magnitude(20000.0));
}

TEST(Gravity, MatchedInverseSquareGivesG0AtSurfaceAndDefinesGeopotential) {
  const Gravity g = inverse_square_matching_g0();
  EXPECT_NEAR(g.magnitude(0.0), 9.80665, 1e-14);
  // Geopotential altitude is the work against this gravity per unit g0: H = (1/g0) int_0^z g dz'.
  // Simpson's rule with 1000 intervals on a smooth integrand over 0..20 km: error ~1e-12 m, far below
  // the 1e-6 m asked for.
  const double z = 20000.0;
  const int n = 1000;
  double sum = g.magnitude(0.0) + g.magnitude(z);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * g.magnitude(z * i / n);
  const double h = sum * (z / n) / 3.0 / 9.80665;
  EXPECT_NEAR(h, geopotential_altitude(z), 1e-6);
}
