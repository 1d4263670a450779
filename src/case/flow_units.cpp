#include "case/flow_units.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "core/constants.hpp"
#include "motion/atmosphere.hpp"

namespace freeflight::deck {

namespace {

// What a deck value is, and how it is read in either kind of deck.
enum class Kind { length, area, time, speed, rate, frequency };

struct KindInfo {
  Dimension dimension;
  const char* name;         // "a time", for messages
  const char* flow_unit;    // what a bare number means in a non-dimensional deck
  const char* example;      // a value with a unit, for messages
  bool bare_in_grid_units;  // dimensional decks: a bare number is in grid units (else it is refused)
};

KindInfo info(Kind k) {
  switch (k) {
    case Kind::length:
      return {Dimension::length, "a length", "grid units", "\"0.5 ft\"", true};
    case Kind::area:
      return {Dimension::area, "an area", "grid units squared", "\"2 ft^2\"", true};
    case Kind::time:
      return {Dimension::time, "a time", "units of L_ref / a_inf", "\"0.001 s\"", false};
    case Kind::speed:
      return {Dimension::velocity, "a speed", "free-stream sound speeds", "\"300 m/s\"", false};
    case Kind::rate:
      return {Dimension::angular_rate, "an angular rate", "radians per unit time L_ref / a_inf",
              "\"10 deg/s\"", false};
    case Kind::frequency:
      return {Dimension::angular_rate, "a frequency", "radians per unit time L_ref / a_inf", "\"5 Hz\"",
              false};
  }
  return {Dimension::none, "", "", "", false};
}

// Whether a value is written with a unit: a string with text after its number. A string that starts
// with no number counts as having one, so that the unit-aware getter reports what is wrong with it.
bool has_unit(const toml::node& n) {
  const auto* s = n.as_string();
  if (!s) return false;
  std::string_view text = s->get();
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{}) return true;
  return std::string_view(end, std::size_t(text.data() + text.size() - end)).find_first_not_of(' ') !=
         std::string_view::npos;
}

// How the elements of a value are written: all bare, all with a unit, or some of each.
enum class Units { bare, given, mixed };
Units units_of(const Table& t, std::string_view key) {
  const toml::node* n = t.toml().get(key);
  if (!n) return Units::bare;
  if (const auto* a = n->as_array()) {
    std::size_t with = 0;
    for (const toml::node& e : *a) with += has_unit(e) ? 1 : 0;
    if (with == 0) return Units::bare;
    return with == a->size() ? Units::given : Units::mixed;
  }
  return has_unit(*n) ? Units::given : Units::bare;
}

[[noreturn]] void refuse_unit(const Table& t, std::string_view key, const KindInfo& i) {
  t.fail(key, fmt::format("found {}, expected {} as a plain number in {}: this deck is non-dimensional (its "
                          "[freestream] gives no altitude, nor pressure and temperature), so its values "
                          "carry no unit",
                          t.raw(key), i.name, i.flow_unit));
}

[[noreturn]] void refuse_bare(const FlowUnits& u, const Table& t, std::string_view key, const KindInfo& i) {
  t.fail(key, fmt::format("found {}, expected {} with its unit: this deck is dimensional ({}): give a unit, "
                          "e.g. {}",
                          t.raw(key), i.name, u.dimensional_by, i.example));
}

// SI -> flow units.
double from_si(const FlowUnits& u, Kind k, double si) {
  const ReferenceScales& s = u.scales;
  switch (k) {
    case Kind::length:
      return si / s.length;
    case Kind::area:
      return si / s.area();
    case Kind::time:
      return si / s.time();
    case Kind::speed:
      return si / s.velocity();
    case Kind::rate:
    case Kind::frequency:
      return si * s.time();
  }
  return si;
}

// Grid units -> flow units (lengths and areas written bare in a dimensional deck).
double from_grid(const FlowUnits& u, Kind k, double v) {
  const double g = u.grid_scale();
  return k == Kind::area ? v * g * g : v * g;
}

// One value of kind `k` in flow units: the checks on how it is written, then the conversion. Every path
// reads the key through a getter first, so that it counts as known and a malformed value or an unknown
// unit is reported as such.
double read_scalar(const FlowUnits& u, const Table& t, std::string_view key, Kind k) {
  const KindInfo i = info(k);
  const bool unit = units_of(t, key) != Units::bare;
  if (!u.scales.dimensional) {
    if (unit) {
      t.quantity(key, i.dimension);
      refuse_unit(t, key, i);
    }
    return t.quantity(key, Dimension::none);
  }
  if (!unit) {
    if (!i.bare_in_grid_units) {
      t.quantity(key, Dimension::none);
      refuse_bare(u, t, key, i);
    }
    return from_grid(u, k, t.quantity(key, Dimension::none));
  }
  return from_si(u, k, t.quantity(key, i.dimension));
}

Vec3 read_vec3(const FlowUnits& u, const Table& t, std::string_view key, Kind k) {
  const KindInfo i = info(k);
  const Units written = units_of(t, key);
  if (written == Units::mixed)
    t.fail(key, fmt::format("found {}, expected three values all with a unit or all bare", t.raw(key)));
  if (!u.scales.dimensional) {
    if (written == Units::given) {
      t.vec3(key, i.dimension);
      refuse_unit(t, key, i);
    }
    return t.vec3(key, Dimension::none);
  }
  if (written == Units::bare) {
    const Vec3 v = t.vec3(key, Dimension::none);
    if (!i.bare_in_grid_units) refuse_bare(u, t, key, i);
    return {from_grid(u, k, v.x), from_grid(u, k, v.y), from_grid(u, k, v.z)};
  }
  const Vec3 si = t.vec3(key, i.dimension);
  return {from_si(u, k, si.x), from_si(u, k, si.y), from_si(u, k, si.z)};
}

}  // namespace

double FlowUnits::length(const Table& t, std::string_view key) const {
  return read_scalar(*this, t, key, Kind::length);
}
double FlowUnits::length_or(const Table& t, std::string_view key, double fallback) const {
  return t.has(key) ? length(t, key) : t.quantity_or(key, Dimension::none, fallback);
}
Vec3 FlowUnits::point(const Table& t, std::string_view key) const {
  return read_vec3(*this, t, key, Kind::length);
}
Vec3 FlowUnits::point_or(const Table& t, std::string_view key, const Vec3& fallback) const {
  return t.has(key) ? point(t, key) : t.vec3_or(key, Dimension::none, fallback);
}
double FlowUnits::area_or(const Table& t, std::string_view key, double fallback) const {
  return t.has(key) ? read_scalar(*this, t, key, Kind::area) : t.quantity_or(key, Dimension::none, fallback);
}
double FlowUnits::time(const Table& t, std::string_view key) const {
  return read_scalar(*this, t, key, Kind::time);
}
double FlowUnits::time_or(const Table& t, std::string_view key, double fallback) const {
  return t.has(key) ? time(t, key) : t.quantity_or(key, Dimension::none, fallback);
}
double FlowUnits::speed_or(const Table& t, std::string_view key, double fallback) const {
  return t.has(key) ? read_scalar(*this, t, key, Kind::speed) : t.quantity_or(key, Dimension::none, fallback);
}
Vec3 FlowUnits::velocity_or(const Table& t, std::string_view key, const Vec3& fallback) const {
  return t.has(key) ? read_vec3(*this, t, key, Kind::speed) : t.vec3_or(key, Dimension::none, fallback);
}
double FlowUnits::rate(const Table& t, std::string_view key) const {
  return read_scalar(*this, t, key, Kind::rate);
}
double FlowUnits::rate_or(const Table& t, std::string_view key, double fallback) const {
  return t.has(key) ? rate(t, key) : t.quantity_or(key, Dimension::none, fallback);
}
double FlowUnits::frequency(const Table& t, std::string_view key) const {
  return read_scalar(*this, t, key, Kind::frequency);
}

namespace {

// A [freestream] or [reference] value that must carry its unit in every deck (a bare number could be SI
// or grid units or flow units).
double with_unit(const Table& t, std::string_view key, Dimension d, std::string_view what,
                 std::string_view example) {
  if (units_of(t, key) == Units::bare) {
    t.quantity(key, Dimension::none);
    t.fail(key, fmt::format("found {}, expected {} with its unit, e.g. {}", t.raw(key), what, example));
  }
  return t.quantity(key, d);
}

}  // namespace

FlowUnits parse_flow_units(const Table& root) {
  FlowUnits u;
  const Table fs = root.table("freestream");
  const bool altitude = fs.has("altitude"), pressure = fs.has("pressure"),
             temperature = fs.has("temperature");
  const std::optional<Table> ref = root.optional_table("reference");
  if (!altitude && !pressure && !temperature) {
    // Non-dimensional: the numbers are in flow units already, and a reference length would size nothing.
    if (ref)
      for (const char* key : {"length", "grid_unit"})
        if (ref->has(key))
          ref->fail(key, fmt::format("found {}, expected no [reference] {} in a non-dimensional deck (its "
                                     "numbers are in flow units already): give [freestream] altitude, or "
                                     "pressure and temperature, to make the deck dimensional",
                                     ref->raw(key), key));
    return u;
  }
  if (altitude && (pressure || temperature)) {
    const char* key = pressure ? "pressure" : "temperature";
    fs.fail(key,
            fmt::format("found {}, expected no {} with altitude = {}: the free stream is Mach + altitude "
                        "(US 1976) or Mach + pressure + temperature, not both",
                        fs.raw(key), key, fs.raw("altitude")));
  }
  if (!altitude && !(pressure && temperature))
    fs.fail(pressure ? "temperature" : "pressure",
            fmt::format("missing: a free stream given by its {} needs its {} too (Mach + pressure + "
                        "temperature), or an altitude instead (Mach + altitude, US 1976)",
                        pressure ? "pressure" : "temperature", pressure ? "temperature" : "pressure"));
  const double gamma = fs.number_or("gamma", constants::gamma_air);
  fs.expect(gamma > 1.0 && gamma < 2.0, "gamma", "a ratio of specific heats 1 < gamma < 2");

  double p = 0.0, t = 0.0, rho = 0.0, a = 0.0;
  if (altitude) {
    u.dimensional_by = "[freestream] altitude";
    const double z = with_unit(fs, "altitude", Dimension::length, "a geometric altitude", "\"20000 ft\"");
    motion::AtmosphereState air;
    try {
      air = motion::us1976(z);
    } catch (const std::domain_error&) {
      fs.fail("altitude", fmt::format("found {}, expected a geometric altitude from -5000 m to 86000 m "
                                      "(-16404 ft to 282152 ft), the range of the US 1976 atmosphere",
                                      fs.raw("altitude")));
    }
    p = air.pressure;
    t = air.temperature;
    rho = air.density;
    // The Standard's sound speed for air; for another gamma, sqrt(gamma p / rho) = sqrt(gamma R T_M).
    a = gamma == constants::gamma_air ? air.speed_of_sound : std::sqrt(gamma * p / rho);
  } else {
    u.dimensional_by = "[freestream] pressure and temperature";
    p = with_unit(fs, "pressure", Dimension::pressure, "a static pressure", "\"101325 Pa\"");
    fs.expect(p > 0.0, "pressure", "a positive static pressure");
    t = with_unit(fs, "temperature", Dimension::temperature, "a static temperature", "\"288.15 K\"");
    fs.expect(t > 0.0, "temperature", "a positive absolute temperature");
    rho = p / (constants::gas_constant_air * t);
    a = std::sqrt(gamma * constants::gas_constant_air * t);
  }

  if (!ref)
    fs.fail(altitude ? "altitude" : "pressure",
            fmt::format("a dimensional free stream ({}) needs a [reference] table: length = the reference "
                        "length L_ref with its unit (e.g. \"2 ft\") and grid_unit = the unit of the grid's "
                        "numbers (e.g. \"in\")",
                        u.dimensional_by));
  if (!ref->has("length"))
    ref->fail("length", fmt::format("missing: a dimensional deck ({}) needs the reference length L_ref "
                                    "with its unit, e.g. length = \"2 ft\"",
                                    u.dimensional_by));
  const double length = with_unit(*ref, "length", Dimension::length, "a reference length", "\"2 ft\"");
  ref->expect(length > 0.0, "length", "a positive reference length");
  if (!ref->has("grid_unit"))
    ref->fail("grid_unit",
              fmt::format("missing: a dimensional deck ({}) needs the unit of the grid's numbers (of the "
                          "grid files and the generators), e.g. grid_unit = \"in\" ({})",
                          u.dimensional_by, unit_list(Dimension::length)));
  const std::string grid_unit = ref->string("grid_unit");
  const std::optional<double> metres = to_si(1.0, grid_unit, Dimension::length);
  if (!metres)
    ref->fail("grid_unit", fmt::format("found \"{}\", expected a length unit ({})", grid_unit,
                                       unit_list(Dimension::length)));

  u.scales.dimensional = true;
  u.scales.length = length;
  u.scales.density = rho;
  u.scales.speed_of_sound = a;
  u.scales.temperature = t;
  u.grid_unit = *metres;
  u.pressure = p;
  return u;
}

}  // namespace freeflight::deck
