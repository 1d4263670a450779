#pragma once
// Physical constants and exact unit factors, SI.

#include <numbers>

namespace freeflight::constants {

inline constexpr double pi = std::numbers::pi;
inline constexpr double deg = pi / 180.0;               // radians per degree
inline constexpr double g0 = 9.80665;                   // standard gravity, m/s^2 (exact)
inline constexpr double foot = 0.3048;                  // m (exact)
inline constexpr double inch = 0.0254;                  // m (exact)
inline constexpr double pound_mass = 0.45359237;        // kg (exact)
inline constexpr double pound_force = pound_mass * g0;  // N
inline constexpr double slug = pound_force / foot;      // kg
inline constexpr double knot = 1852.0 / 3600.0;         // m/s (exact)
inline constexpr double gas_constant_air = 287.0531;    // J/(kg K), US Standard Atmosphere 1976
inline constexpr double gamma_air = 1.4;

}  // namespace freeflight::constants
