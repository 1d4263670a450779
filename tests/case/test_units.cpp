#include <gtest/gtest.h>

#include "case/units.hpp"
#include "core/constants.hpp"

using namespace freeflight;
using namespace freeflight::deck;

// Unit factors are exact definitions (international foot, pound) or short products of them, so the
// conversions agree with hand-computed values to a few ulps.
constexpr double tol = 1e-15;

TEST(Units, ConvertEachDimensionToSI) {
  EXPECT_NEAR(*to_si(1, "ft", Dimension::length), 0.3048, tol);
  EXPECT_NEAR(*to_si(12, "in", Dimension::length), 0.3048, tol);
  EXPECT_NEAR(*to_si(250, "mm", Dimension::length), 0.25, tol);
  EXPECT_NEAR(*to_si(1, "lbm", Dimension::mass), 0.45359237, tol);
  // 1 slug = 1 lbf s^2/ft = 14.593902937... kg
  EXPECT_NEAR(*to_si(1, "slug", Dimension::mass), 14.593902937206364, 1e-12);
  EXPECT_NEAR(*to_si(1, "lbf", Dimension::force), 4.4482216152605, 1e-12);
  EXPECT_NEAR(*to_si(250, "ms", Dimension::time), 0.25, tol);
  EXPECT_NEAR(*to_si(180, "deg", Dimension::angle), constants::pi, tol);
  EXPECT_NEAR(*to_si(1, "kt", Dimension::velocity), 1852.0 / 3600.0, tol);
  EXPECT_NEAR(*to_si(1, "ft/s", Dimension::velocity), 0.3048, tol);
  EXPECT_NEAR(*to_si(1, "slug/ft^3", Dimension::density), 515.3788183931961, 1e-9);
  EXPECT_NEAR(*to_si(1, "slug*ft^2", Dimension::inertia), 1.3558179483314004, 1e-12);
  EXPECT_NEAR(*to_si(1, "lbm*in^2", Dimension::inertia), 0.45359237 * 0.0254 * 0.0254, tol);
  EXPECT_NEAR(*to_si(1, "psi", Dimension::pressure), 6894.757293168361, 1e-8);
  EXPECT_NEAR(*to_si(1, "g0", Dimension::acceleration), 9.80665, tol);
  EXPECT_NEAR(*to_si(32.174048556430446, "ft/s^2", Dimension::acceleration), 9.80665, 1e-12);
  EXPECT_NEAR(*to_si(360, "deg/s", Dimension::angular_rate), 2 * constants::pi, tol);
}

TEST(Units, TemperaturesAreAffine) {
  EXPECT_NEAR(*to_si(0, "degC", Dimension::temperature), 273.15, 1e-12);
  EXPECT_NEAR(*to_si(32, "degF", Dimension::temperature), 273.15, 1e-12);
  EXPECT_NEAR(*to_si(518.67, "degR", Dimension::temperature), 288.15, 1e-12);
  EXPECT_NEAR(*to_si(288.15, "K", Dimension::temperature), 288.15, 0.0);
}

TEST(Units, WrongDimensionOrUnknownUnitIsRefused) {
  EXPECT_FALSE(to_si(1, "slugz", Dimension::mass));
  EXPECT_FALSE(to_si(1, "ft", Dimension::mass));
  EXPECT_FALSE(to_si(1, "m", Dimension::none));
  EXPECT_EQ(unit_list(Dimension::mass), "kg, g, slug, lbm");
}
