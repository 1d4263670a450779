#include "motion/atmosphere.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/constants.hpp"

namespace freeflight::motion {

namespace {

constexpr double r_air = constants::gas_constant_air;  // 287.0531 J/(kg K) = R*/M0
constexpr double g0 = constants::g0;
constexpr double r0 = 6356766.0;  // m, the Standard's effective Earth radius for geopotential altitude
constexpr double sutherland_beta = 1.458e-6;  // kg/(m s K^1/2)
constexpr double sutherland_s = 110.4;        // K

constexpr int n_layers = 7;
// Base geopotential altitudes [m] and molecular-scale temperature gradients [K/m], Standard's Table 4.
constexpr std::array<double, n_layers + 1> base_height = {0.0,     11000.0, 20000.0, 32000.0,
                                                          47000.0, 51000.0, 71000.0, 84852.0};
constexpr std::array<double, n_layers> lapse = {-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002};

// Molecular-weight ratio M/M0 from 80 to 86 km geometric, every 0.5 km (Standard's Table 8).
constexpr double mw_start = 80000.0, mw_step = 500.0;
constexpr std::array<double, 13> molecular_weight_ratio = {1.0,      0.999996, 0.999989, 0.999971, 0.999941,
                                                           0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                                           0.999694, 0.999641, 0.999579};

// Base pressures [Pa] as the Standard tabulates them (its Table 4). They are the Standard's defining
// values: integrating layer by layer from 101325 Pa with the rounded R = 287.0531 instead of
// R*/M0 = 287.05287 drifts from them by up to 1.3e-6 relative at 71 km, so they are taken as printed, as
// the reference tables under verification/reference/atmosphere/ do.
constexpr std::array<double, n_layers> base_pressure = {101325.0, 22632.06, 5474.889, 868.0187,
                                                        110.9063, 66.93887, 3.956420};
// Base molecular-scale temperatures [K], exact from the gradients.
constexpr std::array<double, n_layers> base_temperature = {288.15, 216.65, 216.65, 228.65,
                                                           270.65, 270.65, 214.65};

double layer_pressure(double pb, double tb, double lapse_rate, double dh) {
  if (lapse_rate == 0.0) return pb * std::exp(-g0 * dh / (r_air * tb));
  return pb * std::pow(tb / (tb + lapse_rate * dh), g0 / (r_air * lapse_rate));
}

double molecular_weight_ratio_at(double z) {
  if (z <= mw_start) return 1.0;
  const double s = (z - mw_start) / mw_step;
  const int i = std::min(static_cast<int>(s), static_cast<int>(molecular_weight_ratio.size()) - 2);
  const double f = s - i;
  return molecular_weight_ratio[i] + f * (molecular_weight_ratio[i + 1] - molecular_weight_ratio[i]);
}

}  // namespace

double geopotential_altitude(double geometric_altitude_m) {
  return r0 * geometric_altitude_m / (r0 + geometric_altitude_m);
}

AtmosphereState us1976(double z) {
  if (!(z >= us1976_min_altitude && z <= us1976_max_altitude))
    throw std::domain_error("US 1976 atmosphere: geometric altitude " + std::to_string(z) +
                            " m is outside the model's range -5,000 m to 86,000 m");
  const double h = geopotential_altitude(z);
  int layer = 0;
  while (layer + 1 < n_layers && h >= base_height[layer + 1]) ++layer;
  const double dh = h - base_height[layer];
  const double tb = base_temperature[layer];
  const double t_m = tb + lapse[layer] * dh;  // molecular-scale temperature

  AtmosphereState s;
  s.pressure = layer_pressure(base_pressure[layer], tb, lapse[layer], dh);
  s.temperature = t_m * molecular_weight_ratio_at(z);
  // rho = P M / (R* T) = P / (R T_M), and a = sqrt(gamma R* T / M) = sqrt(gamma R T_M).
  s.density = s.pressure / (r_air * t_m);
  s.speed_of_sound = std::sqrt(constants::gamma_air * r_air * t_m);
  s.dynamic_viscosity = sutherland_beta * std::pow(s.temperature, 1.5) / (s.temperature + sutherland_s);
  return s;
}

AtmosphereState Atmosphere::at(double altitude) const {
  switch (model) {
    case AtmosphereModel::constant:
      return us1976(release_altitude);
    case AtmosphereModel::us1976:
      return us1976(altitude);
  }
  return us1976(release_altitude);  // unreachable: every enumerator is handled above
}

}  // namespace freeflight::motion
