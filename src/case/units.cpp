#include "case/units.hpp"

#include <array>
#include <span>

#include "core/constants.hpp"

namespace freeflight::deck {

namespace {

namespace c = constants;

struct Unit {
  std::string_view name;
  double factor;        // SI = value * factor + offset
  double offset = 0.0;  // only temperatures have one
};

constexpr double lbf_ft = c::pound_force * c::foot;

// The first name of each list is the SI unit; messages list them in this order.
constexpr std::array length_units{Unit{"m", 1.0},     Unit{"cm", 0.01},    Unit{"mm", 0.001},
                                  Unit{"km", 1000.0}, Unit{"ft", c::foot}, Unit{"in", c::inch}};
constexpr std::array area_units{Unit{"m^2", 1.0}, Unit{"cm^2", 1e-4}, Unit{"mm^2", 1e-6},
                                Unit{"ft^2", c::foot* c::foot}, Unit{"in^2", c::inch* c::inch}};
constexpr std::array mass_units{Unit{"kg", 1.0}, Unit{"g", 0.001}, Unit{"slug", c::slug},
                                Unit{"lbm", c::pound_mass}};
constexpr std::array force_units{Unit{"N", 1.0}, Unit{"kN", 1000.0}, Unit{"lbf", c::pound_force}};
constexpr std::array moment_units{Unit{"N*m", 1.0}, Unit{"ft*lbf", lbf_ft}, Unit{"lbf*ft", lbf_ft},
                                  Unit{"in*lbf", c::pound_force* c::inch},
                                  Unit{"lbf*in", c::pound_force* c::inch}};
constexpr std::array time_units{Unit{"s", 1.0}, Unit{"ms", 0.001}, Unit{"min", 60.0}};
constexpr std::array angle_units{Unit{"rad", 1.0}, Unit{"deg", c::deg}};
constexpr std::array angular_rate_units{Unit{"rad/s", 1.0}, Unit{"deg/s", c::deg},
                                        Unit{"rpm", 2.0 * c::pi / 60.0}, Unit{"rev/s", 2.0 * c::pi}};
constexpr std::array velocity_units{Unit{"m/s", 1.0}, Unit{"ft/s", c::foot}, Unit{"kt", c::knot},
                                    Unit{"km/h", 1000.0 / 3600.0}};
constexpr std::array acceleration_units{Unit{"m/s^2", 1.0}, Unit{"ft/s^2", c::foot}, Unit{"g0", c::g0}};
constexpr std::array density_units{
    Unit{"kg/m^3", 1.0}, Unit{"slug/ft^3", c::slug / (c::foot * c::foot * c::foot)}, Unit{"g/cm^3", 1000.0}};
constexpr std::array inertia_units{Unit{"kg*m^2", 1.0}, Unit{"slug*ft^2", c::slug* c::foot* c::foot},
                                   Unit{"lbm*in^2", c::pound_mass* c::inch* c::inch},
                                   Unit{"lbm*ft^2", c::pound_mass* c::foot* c::foot}};
constexpr std::array pressure_units{Unit{"Pa", 1.0},
                                    Unit{"kPa", 1000.0},
                                    Unit{"bar", 1e5},
                                    Unit{"atm", 101325.0},
                                    Unit{"psi", c::pound_force / (c::inch * c::inch)},
                                    Unit{"psf", c::pound_force / (c::foot * c::foot)},
                                    Unit{"lbf/ft^2", c::pound_force / (c::foot * c::foot)}};
constexpr std::array temperature_units{Unit{"K", 1.0}, Unit{"degC", 1.0, 273.15}, Unit{"degR", 5.0 / 9.0},
                                       Unit{"degF", 5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0}};
constexpr std::array viscosity_units{Unit{"Pa*s", 1.0}, Unit{"kg/(m*s)", 1.0},
                                     Unit{"slug/(ft*s)", c::slug / c::foot}};

std::span<const Unit> units_of(Dimension d) {
  switch (d) {
    case Dimension::none:
      return {};
    case Dimension::length:
      return length_units;
    case Dimension::area:
      return area_units;
    case Dimension::mass:
      return mass_units;
    case Dimension::force:
      return force_units;
    case Dimension::moment:
      return moment_units;
    case Dimension::time:
      return time_units;
    case Dimension::angle:
      return angle_units;
    case Dimension::angular_rate:
      return angular_rate_units;
    case Dimension::velocity:
      return velocity_units;
    case Dimension::acceleration:
      return acceleration_units;
    case Dimension::density:
      return density_units;
    case Dimension::inertia:
      return inertia_units;
    case Dimension::pressure:
      return pressure_units;
    case Dimension::temperature:
      return temperature_units;
    case Dimension::viscosity:
      return viscosity_units;
  }
  return {};
}

}  // namespace

std::string_view dimension_name(Dimension d) {
  switch (d) {
    case Dimension::none:
      return "dimensionless";
    case Dimension::length:
      return "length";
    case Dimension::area:
      return "area";
    case Dimension::mass:
      return "mass";
    case Dimension::force:
      return "force";
    case Dimension::moment:
      return "moment";
    case Dimension::time:
      return "time";
    case Dimension::angle:
      return "angle";
    case Dimension::angular_rate:
      return "angular rate";
    case Dimension::velocity:
      return "velocity";
    case Dimension::acceleration:
      return "acceleration";
    case Dimension::density:
      return "density";
    case Dimension::inertia:
      return "inertia";
    case Dimension::pressure:
      return "pressure";
    case Dimension::temperature:
      return "temperature";
    case Dimension::viscosity:
      return "viscosity";
  }
  return "?";
}

std::string unit_list(Dimension d) {
  std::string s;
  for (const Unit& u : units_of(d)) {
    if (!s.empty()) s += ", ";
    s += u.name;
  }
  return s;
}

std::optional<double> to_si(double value, std::string_view unit, Dimension d) {
  for (const Unit& u : units_of(d))
    if (u.name == unit) return value * u.factor + u.offset;
  return std::nullopt;
}

}  // namespace freeflight::deck
