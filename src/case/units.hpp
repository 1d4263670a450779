#pragma once
// Units of the case deck. Every dimensional value may carry a unit ("62.7 slug", "20000 ft"); a bare
// number is SI (angles excepted: they need their unit). Conversion to SI happens here, once (DESIGN.md
// "Units").

#include <optional>
#include <string>
#include <string_view>

namespace freeflight::deck {

enum class Dimension {
  none,  // a pure number: no unit allowed
  length,
  area,
  mass,
  force,
  moment,
  time,
  angle,
  angular_rate,
  velocity,
  acceleration,
  density,
  inertia,
  pressure,
  temperature,
  viscosity,
  gravitational_parameter,  // mu = G M, m^3/s^2
};

// What the dimension is called in messages ("mass").
std::string_view dimension_name(Dimension d);
// The accepted unit names, for messages ("kg, g, slug, lbm").
std::string unit_list(Dimension d);
// Converts `value` in `unit` to SI: one of `d`'s listed units, or a product of powers of base units
// whose dimension is `d`'s ("kg*cm^2", "slug*in^2", "kg/(m*s)"). Returns nothing otherwise.
std::optional<double> to_si(double value, std::string_view unit, Dimension d);

}  // namespace freeflight::deck
