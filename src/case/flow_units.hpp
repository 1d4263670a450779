#pragma once
// Reading the dimensional values of a flow deck into the flow solver's non-dimensional units (DESIGN.md
// "Units"; core/reference_scales.hpp). In a non-dimensional deck (no reference length, the free stream a
// bare Mach number) every value is a bare number already in flow units, as before; in a dimensional deck
// lengths, times, speeds and rates must carry their unit ("0.5 ft", "2 ms", "300 m/s", "10 deg/s") and are
// converted with the case's scales — a bare number there is refused for a dimensional key (it could mean
// either). Angles always need their unit. Grid coordinates are in `grid_unit` (x* = x grid_unit / L_ref).
// The object is made once per deck, before any key that needs it is read.

#include <string>
#include <string_view>

#include "case/deck_table.hpp"
#include "core/reference_scales.hpp"
#include "core/vec3.hpp"

namespace freeflight::deck {

struct FlowUnits {
  ReferenceScales scales;  // all 1 for a non-dimensional deck
  double grid_unit = 1.0;  // metres per grid unit (dimensional decks), 1 otherwise
  // What made the deck dimensional, for messages: "[freestream] altitude" or "[freestream] pressure and
  // temperature"; empty for a non-dimensional deck.
  std::string dimensional_by;
  double pressure = 1.0;  // p_inf, Pa (dimensional decks; = scales.pressure() / gamma), 1 otherwise
  // Non-dimensional length per grid unit: grid_unit / L_ref (1 for a non-dimensional deck).
  double grid_scale() const { return scales.dimensional ? grid_unit / scales.length : 1.0; }

  // Each reads `key` of `t` and returns it in flow units (throws InputError naming file:line and key).
  // Lengths: a bare number is in GRID units in either kind of deck (coordinates and lengths in a deck
  // about a grid are the grid's), a value with a unit is converted.
  double length(const Table& t, std::string_view key) const;
  double length_or(const Table& t, std::string_view key, double fallback) const;
  Vec3 point(const Table& t, std::string_view key) const;  // [x, y, z] in grid units, or with a unit each
  Vec3 point_or(const Table& t, std::string_view key, const Vec3& fallback) const;
  double area_or(const Table& t, std::string_view key, double fallback) const;  // grid units^2
  double time(const Table& t, std::string_view key) const;
  double time_or(const Table& t, std::string_view key, double fallback) const;
  double speed_or(const Table& t, std::string_view key, double fallback) const;
  Vec3 velocity_or(const Table& t, std::string_view key, const Vec3& fallback) const;
  double rate(const Table& t, std::string_view key) const;  // angular rate: "deg/s", "rad/s"; rad per t*
  double rate_or(const Table& t, std::string_view key, double fallback) const;
  double frequency(const Table& t, std::string_view key) const;  // "Hz", "rad/s"; rad per unit t*

  // Converters for values already in SI (tables read from files, the pose table's times in s).
  double time_from_si(double seconds) const { return scales.dimensional ? seconds / scales.time() : seconds; }
  double length_from_si(double metres) const { return scales.dimensional ? metres / scales.length : metres; }
};

// The units of a flow deck from its [freestream] and [reference] tables (grid units, reference length);
// non-dimensional when it gives neither an altitude nor a pressure and temperature. Dimensional:
//   [freestream] altitude = "20000 ft" (US 1976, motion/atmosphere.hpp), or pressure = "..." and
//   temperature = "..." (rho = p / (R T), a = sqrt(gamma R T), R of the 1976 Standard), each with its unit;
//   [reference] length = "2 ft" (L_ref, with its unit) and grid_unit = "in" (any length unit).
// gamma is [freestream] gamma (default 1.4). Throws InputError naming the key.
FlowUnits parse_flow_units(const Table& root);

}  // namespace freeflight::deck
