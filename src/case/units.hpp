#pragma once
// Units of the case deck. Every dimensional value may carry a unit ("62.7 slug", "20000 ft"); a bare
// number is SI. Conversion to SI happens here, once (DESIGN.md "Units").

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
};

// What the dimension is called in messages ("mass").
std::string_view dimension_name(Dimension d);
// The accepted unit names, for messages ("kg, g, slug, lbm").
std::string unit_list(Dimension d);
// Converts `value` in `unit` to SI. Returns nothing when the unit is not one of `d`'s.
std::optional<double> to_si(double value, std::string_view unit, Dimension d);

}  // namespace freeflight::deck
