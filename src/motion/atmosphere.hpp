#pragma once
// The US Standard Atmosphere 1976 (NOAA/NASA/USAF, 1976) below 86 km geometric altitude, and the
// atmosphere choice of a trajectory run (DESIGN.md "The pinned mode, precisely": Beggar holds the release
// state, `constant`; freeflight can also follow the 1976 atmosphere, `us1976`).
//
// The model: seven layers of linear molecular-scale temperature T_M in geopotential altitude H, from the
// sea-level state (288.15 K, 101325 Pa) up to H = 84.852 km (z = 86 km geometric), with the hydrostatic
// equation integrated exactly in each layer, constants R = R*/M0 = 287.0531 J/(kg K), g0 = 9.80665 m/s^2
// and H = r0 z / (r0 + z) with r0 = 6356.766 km. Between 80 and 86 km the kinetic temperature is T_M times
// the molecular-weight ratio M/M0 of the Standard's Table 8 (linearly interpolated); below 80 km the two
// are equal. Viscosity follows Sutherland's law with the Standard's beta = 1.458e-6 kg/(m s K^1/2) and
// S = 110.4 K.

#include <array>

#include "core/enum_names.hpp"

namespace freeflight::motion {

struct AtmosphereState {
  double temperature = 0.0;        // kinetic temperature, K
  double pressure = 0.0;           // Pa
  double density = 0.0;            // kg/m^3
  double speed_of_sound = 0.0;     // m/s
  double dynamic_viscosity = 0.0;  // Pa s
};

// Limits of the model, geometric altitude in m. The Standard's own tables start at -5 km; the lower layer
// is extended down to there (the PDAS reference table has a row at -5,000 ft).
inline constexpr double us1976_min_altitude = -5000.0;
inline constexpr double us1976_max_altitude = 86000.0;

// Geopotential altitude H [m] for geometric altitude z [m]: H = r0 z / (r0 + z).
double geopotential_altitude(double geometric_altitude_m);

// The 1976 state at geometric altitude z [m]. Throws std::domain_error outside
// [us1976_min_altitude, us1976_max_altitude].
AtmosphereState us1976(double geometric_altitude_m);

enum class AtmosphereModel { constant, us1976 };
inline constexpr EnumName<AtmosphereModel> atmosphere_model_names[] = {
    {AtmosphereModel::constant, "constant"}, {AtmosphereModel::us1976, "us1976"}};
constexpr std::span<const EnumName<AtmosphereModel>> enum_names(AtmosphereModel) {
  return atmosphere_model_names;
}

// The atmosphere of a run. `constant` returns the release-altitude state whatever the altitude (Beggar);
// `us1976` the state at the current altitude.
struct Atmosphere {
  AtmosphereModel model = AtmosphereModel::constant;
  double release_altitude = 0.0;  // geometric, m
  AtmosphereState at(double altitude) const;
};

}  // namespace freeflight::motion
