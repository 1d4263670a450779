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

TEST(Units, CompoundUnitsOfTheRightDimensionAreAccepted) {
  EXPECT_NEAR(*to_si(1, "kg*cm^2", Dimension::inertia), 1e-4, tol);
  EXPECT_NEAR(*to_si(1, "slug*in^2", Dimension::inertia), constants::slug * 0.0254 * 0.0254, tol);
  EXPECT_NEAR(*to_si(2, "g*mm^2", Dimension::inertia), 2e-9, 1e-24);
  EXPECT_NEAR(*to_si(1, "kN*m", Dimension::moment), 1000.0, 1e-12);
  EXPECT_NEAR(*to_si(1, "lbf*ft", Dimension::moment), 4.4482216152605 * 0.3048, 1e-12);
  EXPECT_NEAR(*to_si(1, "kg/(m*s)", Dimension::viscosity), 1.0, tol);
  EXPECT_NEAR(*to_si(1, "kg*m^-3", Dimension::density), 1.0, tol);
  EXPECT_NEAR(*to_si(1, "lbm/ft^3", Dimension::density), 0.45359237 / (0.3048 * 0.3048 * 0.3048), 1e-12);
  EXPECT_NEAR(*to_si(1, "ft^3/s^2", Dimension::gravitational_parameter), 0.3048 * 0.3048 * 0.3048, tol);
  EXPECT_NEAR(*to_si(90, "deg/min", Dimension::angular_rate), constants::pi / 120.0, tol);
  EXPECT_NEAR(*to_si(1, "km/s", Dimension::velocity), 1000.0, 1e-12);
  EXPECT_NEAR(*to_si(1, "N/m^2", Dimension::pressure), 1.0, tol);
  // Division binds to the next power only: kg/m*s is (kg/m)*s.
  EXPECT_FALSE(to_si(1, "kg/m*s", Dimension::viscosity));
}

TEST(Units, CompoundUnitsOfAnotherDimensionOrMalformedAreRefused) {
  EXPECT_FALSE(to_si(1, "kg*cm", Dimension::inertia));
  EXPECT_FALSE(to_si(1, "N*m", Dimension::angle));
  EXPECT_FALSE(to_si(1, "ft/s", Dimension::angular_rate));
  EXPECT_FALSE(to_si(1, "kg**m^2", Dimension::inertia));
  EXPECT_FALSE(to_si(1, "kg*m^", Dimension::inertia));
  EXPECT_FALSE(to_si(1, "(kg*m^2", Dimension::inertia));
  EXPECT_FALSE(to_si(1, "kg*m^2)", Dimension::inertia));
  EXPECT_FALSE(to_si(1, "kg * m^2", Dimension::inertia));
  EXPECT_FALSE(to_si(1, "K*s", Dimension::temperature));
  EXPECT_FALSE(to_si(1, "", Dimension::length));
}
