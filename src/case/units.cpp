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
                                        Unit{"rpm", 2.0 * c::pi / 60.0}, Unit{"rev/s", 2.0 * c::pi},
                                        Unit{"Hz", 2.0 * c::pi}};  // Hz: cycles per second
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
constexpr std::array gravitational_parameter_units{Unit{"m^3/s^2", 1.0}, Unit{"km^3/s^2", 1e9},
                                                   Unit{"ft^3/s^2", c::foot* c::foot* c::foot}};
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
    case Dimension::gravitational_parameter:
      return gravitational_parameter_units;
  }
  return {};
}

// Exponents of mass, length, time and angle (radian counted as its own base, so that "deg/s" is an
// angular rate and "N*m" is not confused with an angle).
using Exponents = std::array<int, 4>;

Exponents exponents_of(Dimension d) {
  switch (d) {
    case Dimension::length:
      return {0, 1, 0, 0};
    case Dimension::area:
      return {0, 2, 0, 0};
    case Dimension::mass:
      return {1, 0, 0, 0};
    case Dimension::force:
      return {1, 1, -2, 0};
    case Dimension::moment:
      return {1, 2, -2, 0};
    case Dimension::time:
      return {0, 0, 1, 0};
    case Dimension::angle:
      return {0, 0, 0, 1};
    case Dimension::angular_rate:
      return {0, 0, -1, 1};
    case Dimension::velocity:
      return {0, 1, -1, 0};
    case Dimension::acceleration:
      return {0, 1, -2, 0};
    case Dimension::density:
      return {1, -3, 0, 0};
    case Dimension::inertia:
      return {1, 2, 0, 0};
    case Dimension::pressure:
      return {1, -1, -2, 0};
    case Dimension::viscosity:
      return {1, -1, -1, 0};
    case Dimension::gravitational_parameter:
      return {0, 3, -2, 0};
    case Dimension::none:
    case Dimension::temperature:
      break;
  }
  return {0, 0, 0, 0};
}

struct BaseUnit {
  std::string_view name;
  double factor;
  Exponents exponents;
};

constexpr Exponents M{1, 0, 0, 0}, L{0, 1, 0, 0}, T{0, 0, 1, 0}, A{0, 0, 0, 1}, F{1, 1, -2, 0},
    P{1, -1, -2, 0}, V{0, 1, -1, 0}, G{0, 1, -2, 0}, R{0, 0, -1, 1};
constexpr std::array base_units{BaseUnit{"m", 1.0, L},
                                BaseUnit{"cm", 0.01, L},
                                BaseUnit{"mm", 0.001, L},
                                BaseUnit{"km", 1000.0, L},
                                BaseUnit{"ft", c::foot, L},
                                BaseUnit{"in", c::inch, L},
                                BaseUnit{"kg", 1.0, M},
                                BaseUnit{"g", 0.001, M},
                                BaseUnit{"slug", c::slug, M},
                                BaseUnit{"lbm", c::pound_mass, M},
                                BaseUnit{"s", 1.0, T},
                                BaseUnit{"ms", 0.001, T},
                                BaseUnit{"min", 60.0, T},
                                BaseUnit{"h", 3600.0, T},
                                BaseUnit{"N", 1.0, F},
                                BaseUnit{"kN", 1000.0, F},
                                BaseUnit{"lbf", c::pound_force, F},
                                BaseUnit{"Pa", 1.0, P},
                                BaseUnit{"kPa", 1000.0, P},
                                BaseUnit{"bar", 1e5, P},
                                BaseUnit{"atm", 101325.0, P},
                                BaseUnit{"psi", c::pound_force / (c::inch * c::inch), P},
                                BaseUnit{"psf", c::pound_force / (c::foot * c::foot), P},
                                BaseUnit{"rad", 1.0, A},
                                BaseUnit{"deg", c::deg, A},
                                BaseUnit{"rev", 2.0 * c::pi, A},
                                BaseUnit{"rpm", 2.0 * c::pi / 60.0, R},
                                BaseUnit{"kt", c::knot, V},
                                BaseUnit{"g0", c::g0, G}};

struct CompoundUnit {
  double factor = 1.0;
  Exponents exponents{0, 0, 0, 0};
};

// Recursive descent over  unit := power (('*' | '/') power)* ;  power := atom ('^' ['-'] digit+)? ;
// atom := name | '(' unit ')'.  '/' divides by the next power only: "kg/m*s" is (kg/m)*s.
class CompoundParser {
 public:
  explicit CompoundParser(std::string_view text) : m_text(text) {}
  std::optional<CompoundUnit> parse() {
    const std::optional<CompoundUnit> u = unit();
    if (!u || m_pos != m_text.size()) return std::nullopt;
    return u;
  }

 private:
  static CompoundUnit combine(CompoundUnit a, const CompoundUnit& b, int sign) {
    a.factor = sign > 0 ? a.factor * b.factor : a.factor / b.factor;
    for (std::size_t e = 0; e < 4; ++e) a.exponents[e] += sign * b.exponents[e];
    return a;
  }
  std::optional<CompoundUnit> unit() {
    std::optional<CompoundUnit> u = power();
    while (u && m_pos < m_text.size() && (m_text[m_pos] == '*' || m_text[m_pos] == '/')) {
      const int sign = m_text[m_pos++] == '*' ? 1 : -1;
      const std::optional<CompoundUnit> next = power();
      if (!next) return std::nullopt;
      u = combine(*u, *next, sign);
    }
    return u;
  }
  std::optional<CompoundUnit> power() {
    const std::optional<CompoundUnit> a = atom();
    if (!a || m_pos >= m_text.size() || m_text[m_pos] != '^') return a;
    ++m_pos;
    const bool negative = m_pos < m_text.size() && m_text[m_pos] == '-';
    if (negative) ++m_pos;
    int n = 0, digits = 0;
    while (m_pos < m_text.size() && m_text[m_pos] >= '0' && m_text[m_pos] <= '9' && digits < 2) {
      n = 10 * n + (m_text[m_pos++] - '0');
      ++digits;
    }
    if (digits == 0) return std::nullopt;
    CompoundUnit p;
    for (int i = 0; i < n; ++i) p = combine(p, *a, 1);
    return negative ? combine(CompoundUnit{}, p, -1) : p;
  }
  std::optional<CompoundUnit> atom() {
    if (m_pos < m_text.size() && m_text[m_pos] == '(') {
      if (++m_depth > 8) return std::nullopt;
      ++m_pos;
      const std::optional<CompoundUnit> u = unit();
      if (!u || m_pos >= m_text.size() || m_text[m_pos] != ')') return std::nullopt;
      ++m_pos;
      --m_depth;
      return u;
    }
    const std::size_t start = m_pos;
    auto letter = [](char ch) { return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z'); };
    while (m_pos < m_text.size() &&
           (letter(m_text[m_pos]) || (m_pos > start && m_text[m_pos] >= '0' && m_text[m_pos] <= '9')))
      ++m_pos;
    const std::string_view name = m_text.substr(start, m_pos - start);
    for (const BaseUnit& b : base_units)
      if (b.name == name) return CompoundUnit{b.factor, b.exponents};
    return std::nullopt;
  }

  std::string_view m_text;
  std::size_t m_pos = 0;
  int m_depth = 0;
};

std::optional<CompoundUnit> parse_compound_unit(std::string_view text) {
  return CompoundParser(text).parse();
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
    case Dimension::gravitational_parameter:
      return "gravitational parameter";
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
  // Not a listed name: a product of powers of base units ("kg*cm^2"), accepted when its dimension fits.
  // Temperatures have offsets and never combine.
  if (d == Dimension::none || d == Dimension::temperature) return std::nullopt;
  const std::optional<CompoundUnit> c = parse_compound_unit(unit);
  if (!c || c->exponents != exponents_of(d)) return std::nullopt;
  return value * c->factor;
}

}  // namespace freeflight::deck
