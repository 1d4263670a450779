#pragma once
// Gravity on a flat, non-rotating Earth (issue 4 item 5): either the constant standard value or the
// inverse-square law g(h) = mu / (R + h)^2. It always points along -y of the inertial (CFD) frame, which is
// "down" in DESIGN.md "Conventions".

#include "core/constants.hpp"
#include "core/enum_names.hpp"
#include "core/vec3.hpp"

namespace freeflight::motion {

enum class GravityModel { constant, inverse_square };
inline constexpr EnumName<GravityModel> gravity_model_names[] = {
    {GravityModel::constant, "constant"}, {GravityModel::inverse_square, "inverse_square"}};
constexpr std::span<const EnumName<GravityModel>> enum_names(GravityModel) { return gravity_model_names; }

struct Gravity {
  GravityModel model = GravityModel::constant;
  double g0 = constants::g0;         // m/s^2, used by `constant`
  double mu = 3.986004418e14;        // m^3/s^2, Earth's gravitational parameter (WGS-84), `inverse_square`
  double planet_radius = 6356766.0;  // m, the US 1976 r0, `inverse_square`

  // Magnitude at geometric altitude `altitude` [m] above the planet's surface.
  double magnitude(double altitude) const;
  // Acceleration in the inertial frame: (0, -magnitude, 0).
  Vec3 acceleration(double altitude) const { return {0.0, -magnitude(altitude), 0.0}; }
};

// The inverse-square model scaled so that it gives exactly g0 at the surface: mu = g0 r0^2. This is the
// gravity model behind the US 1976 geopotential altitude.
Gravity inverse_square_matching_g0(double g0 = constants::g0, double planet_radius = 6356766.0);

}  // namespace freeflight::motion
