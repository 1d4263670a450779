// The units of a flow deck (case/flow_units.hpp): which decks are dimensional, the reference scales they
// give, how each kind of value is converted, and what is refused.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "case/deck_table.hpp"
#include "case/flow_units.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "motion/atmosphere.hpp"

using namespace freeflight;
using namespace freeflight::deck;

namespace {

// A deck of [freestream] `fs`, `rest` after it (a [reference], a [values] table of keys to read).
std::unique_ptr<Deck> deck_of(std::string_view fs, std::string_view rest) {
  return Deck::parse(fmt::format("[freestream]\nmach = 2.0\n{}\n{}\n", fs, rest), "u.toml");
}

FlowUnits units_of(std::string_view fs, std::string_view rest) {
  return parse_flow_units(deck_of(fs, rest)->root());
}

std::string error_of(std::string_view fs, std::string_view rest) {
  try {
    units_of(fs, rest);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* ref_2ft_in = "[reference]\nlength = \"2 ft\"\ngrid_unit = \"in\"";
constexpr const char* altitude_20kft = "altitude = \"20000 ft\"";

// Reads `[values] key` with `read` in the units of the deck; returns the value or the message.
template <class Read>
std::string read_error(std::string_view fs, std::string_view ref, std::string_view value, Read read) {
  const auto d = deck_of(fs, fmt::format("{}\n[values]\n{}", ref, value));
  const FlowUnits u = parse_flow_units(d->root());
  try {
    read(u, d->root().table("values"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FlowUnits, ABareMachNumberIsNonDimensional) {
  const auto d = deck_of("", "[values]\nx = 0.25\np = [1, 2, 3]\nt = 0.01");
  const FlowUnits u = parse_flow_units(d->root());
  EXPECT_FALSE(u.scales.dimensional);
  EXPECT_EQ(u.grid_scale(), 1.0);
  EXPECT_EQ(u.scales.time(), 1.0);
  const Table v = d->root().table("values");
  EXPECT_EQ(u.length(v, "x"), 0.25);
  EXPECT_EQ(u.point(v, "p").z, 3.0);
  EXPECT_EQ(u.time(v, "t"), 0.01);
  EXPECT_EQ(u.rate_or(v, "missing", 0.5), 0.5);
}

TEST(FlowUnits, AltitudeGivesTheUs1976State) {
  const FlowUnits u = units_of(altitude_20kft, ref_2ft_in);
  const motion::AtmosphereState air = motion::us1976(20000.0 * constants::foot);
  ASSERT_TRUE(u.scales.dimensional);
  EXPECT_EQ(u.scales.density, air.density);
  EXPECT_EQ(u.scales.speed_of_sound, air.speed_of_sound);
  EXPECT_EQ(u.scales.temperature, air.temperature);
  EXPECT_EQ(u.pressure, air.pressure);
  EXPECT_EQ(u.scales.length, 2.0 * constants::foot);
  EXPECT_EQ(u.grid_unit, constants::inch);
  EXPECT_EQ(u.grid_scale(), constants::inch / (2.0 * constants::foot));
  EXPECT_EQ(u.dimensional_by, "[freestream] altitude");
  // The PDAS table at 20,000 ft (verification/reference/atmosphere/): 1.267e-3 slug/ft^3 = 0.6530 kg/m^3,
  // 1036.9 ft/s = 316.05 m/s, to its printed digits.
  EXPECT_NEAR(u.scales.density, 1.267e-3 * constants::slug / std::pow(constants::foot, 3), 0.0003);
  EXPECT_NEAR(u.scales.speed_of_sound, 1036.9 * constants::foot, 0.02);
}

TEST(FlowUnits, PressureAndTemperatureGiveThePerfectGasState) {
  const FlowUnits u = units_of("pressure = \"50 kPa\"\ntemperature = \"250 K\"\ngamma = 1.3",
                               "[reference]\nlength = \"0.5 m\"\ngrid_unit = \"mm\"");
  const double r = constants::gas_constant_air;
  EXPECT_EQ(u.scales.density, 50000.0 / (r * 250.0));
  EXPECT_EQ(u.scales.speed_of_sound, std::sqrt(1.3 * r * 250.0));
  EXPECT_EQ(u.scales.temperature, 250.0);
  EXPECT_EQ(u.pressure, 50000.0);
  EXPECT_EQ(u.scales.length, 0.5);
  EXPECT_EQ(u.grid_scale(), 0.001 / 0.5);
  EXPECT_EQ(u.dimensional_by, "[freestream] pressure and temperature");
}

TEST(FlowUnits, TheScalesProductsAreThoseOfTheFreeStream) {
  const FlowUnits u = units_of("pressure = \"14.7 psi\"\ntemperature = \"518.67 degR\"", ref_2ft_in);
  const ReferenceScales& s = u.scales;
  const double gamma = constants::gamma_air;
  // rho a^2 = gamma p exactly in exact arithmetic; a few ulps of the products apart in floating point.
  EXPECT_NEAR(s.pressure() / gamma, u.pressure, 4e-16 * u.pressure);
  EXPECT_EQ(s.time(), s.length / s.speed_of_sound);
  EXPECT_EQ(s.force(), s.pressure() * s.length * s.length);
  EXPECT_EQ(s.moment(), s.force() * s.length);
  EXPECT_EQ(s.area(), s.length * s.length);
  // q_inf = rho V^2 / 2 = gamma p M^2 / 2 at Mach 2: the unit of p* times gamma M^2 / 2 ... / gamma.
  const double v = 2.0 * s.velocity();
  EXPECT_NEAR(0.5 * s.density * v * v, 0.5 * gamma * u.pressure * 4.0, 1e-15 * u.pressure * 4.0);
}

TEST(FlowUnits, ValuesAreConvertedIntoFlowUnits) {
  const auto d = deck_of(altitude_20kft, fmt::format("{}\n[values]\n"
                                                     "bare_length = 12\n"
                                                     "length = \"1 ft\"\n"
                                                     "point = [\"1 ft\", \"0 m\", \"12 in\"]\n"
                                                     "grid_point = [24, 0, -12]\n"
                                                     "area = \"1 ft^2\"\n"
                                                     "grid_area = 24\n"
                                                     "dt = \"1 ms\"\n"
                                                     "speed = \"300 m/s\"\n"
                                                     "velocity = [\"-100 m/s\", \"0 m/s\", \"0 ft/s\"]\n"
                                                     "rate = \"10 deg/s\"\n"
                                                     "frequency = \"5 Hz\"",
                                                     ref_2ft_in));
  const FlowUnits u = parse_flow_units(d->root());
  const Table v = d->root().table("values");
  const ReferenceScales& s = u.scales;
  EXPECT_EQ(u.length(v, "bare_length"), 12.0 * u.grid_scale());  // grid units
  EXPECT_EQ(u.length(v, "length"), constants::foot / s.length);
  EXPECT_EQ(u.point(v, "point").x, constants::foot / s.length);
  EXPECT_EQ(u.point(v, "point").z, 12.0 * constants::inch / s.length);
  EXPECT_EQ(u.point(v, "grid_point").z, -12.0 * u.grid_scale());
  EXPECT_EQ(u.area_or(v, "area", 0.0), constants::foot * constants::foot / s.area());
  EXPECT_EQ(u.area_or(v, "grid_area", 0.0), 24.0 * u.grid_scale() * u.grid_scale());
  EXPECT_EQ(u.time(v, "dt"), 0.001 / s.time());
  EXPECT_EQ(u.speed_or(v, "speed", 0.0), 300.0 / s.speed_of_sound);
  EXPECT_EQ(u.velocity_or(v, "velocity", {}).x, -100.0 / s.speed_of_sound);
  EXPECT_EQ(u.rate(v, "rate"), 10.0 * constants::deg * s.time());
  EXPECT_DOUBLE_EQ(u.frequency(v, "frequency"), 2.0 * constants::pi * 5.0 * s.time());
  // Absent keys give their fallback unconverted.
  EXPECT_EQ(u.time_or(v, "missing", 0.25), 0.25);
  EXPECT_EQ(u.point_or(v, "missing", Vec3{1, 2, 3}).y, 2.0);
  // And back: SI values of tables.
  EXPECT_EQ(u.time_from_si(s.time()), 1.0);
  EXPECT_EQ(u.length_from_si(s.length), 1.0);
}

TEST(FlowUnits, ABareTimeSpeedOrRateInADimensionalDeckIsRefused) {
  const auto time = [](const FlowUnits& u, const Table& t) { u.time(t, "dt"); };
  EXPECT_EQ(read_error(altitude_20kft, ref_2ft_in, "dt = 1e-4", time),
            "u.toml:8:6: values.dt: found 0.0001, expected a time with its unit: this deck is dimensional "
            "([freestream] altitude): give a unit, e.g. \"0.001 s\"");
  EXPECT_EQ(read_error("pressure = \"1 atm\"\ntemperature = \"300 K\"", ref_2ft_in, "dt = \"2\"", time),
            "u.toml:9:6: values.dt: found \"2\", expected a time with its unit: this deck is dimensional "
            "([freestream] pressure and temperature): give a unit, e.g. \"0.001 s\"");
  const auto velocity = [](const FlowUnits& u, const Table& t) { u.velocity_or(t, "v", {}); };
  EXPECT_NE(
      read_error(altitude_20kft, ref_2ft_in, "v = [0.5, 0, 0]", velocity)
          .find("expected a speed with its unit: this deck is dimensional ([freestream] altitude): give "
                "a unit, e.g. \"300 m/s\""),
      std::string::npos);
  const auto rate = [](const FlowUnits& u, const Table& t) { u.rate(t, "rate"); };
  EXPECT_NE(read_error(altitude_20kft, ref_2ft_in, "rate = 0.1", rate).find("e.g. \"10 deg/s\""),
            std::string::npos);
}

TEST(FlowUnits, AUnitInANonDimensionalDeckIsRefused) {
  const auto time = [](const FlowUnits& u, const Table& t) { u.time(t, "dt"); };
  EXPECT_EQ(read_error("", "", "dt = \"1 ms\"", time),
            "u.toml:6:6: values.dt: found \"1 ms\", expected a time as a plain number in units of L_ref / "
            "a_inf: this deck is non-dimensional (its [freestream] gives no altitude, nor pressure and "
            "temperature), so its values carry no unit");
  // A unit the dimension does not know is named as such first.
  EXPECT_NE(read_error("", "", "dt = \"1 parsec\"", time).find("unknown unit \"parsec\""), std::string::npos);
}

TEST(FlowUnits, APointIsAllInGridUnitsOrAllWithUnits) {
  const auto point = [](const FlowUnits& u, const Table& t) { u.point(t, "p"); };
  EXPECT_EQ(
      read_error(altitude_20kft, ref_2ft_in, "p = [1, \"2 in\", 3]", point),
      "u.toml:8:5: values.p: found [ 1, '2 in', 3 ], expected three values all with a unit or all bare");
}

TEST(FlowUnits, TheFreeStreamIsGivenOneWay) {
  EXPECT_EQ(
      error_of("altitude = \"3 km\"\npressure = \"50 kPa\"", ref_2ft_in),
      "u.toml:4:12: freestream.pressure: found \"50 kPa\", expected no pressure with altitude = \"3 km\": "
      "the free stream is Mach + altitude (US 1976) or Mach + pressure + temperature, not both");
  EXPECT_NE(error_of("pressure = \"50 kPa\"", ref_2ft_in)
                .find("freestream.temperature: missing: a free stream given by its pressure needs its "
                      "temperature too"),
            std::string::npos);
  EXPECT_NE(error_of("temperature = \"250 K\"", ref_2ft_in).find("freestream.pressure: missing"),
            std::string::npos);
}

TEST(FlowUnits, FreeStreamValuesNeedTheirUnitAndRange) {
  EXPECT_EQ(error_of("altitude = 6000", ref_2ft_in),
            "u.toml:3:12: freestream.altitude: found 6000, expected a geometric altitude with its unit, e.g. "
            "\"20000 ft\"");
  EXPECT_EQ(
      error_of("altitude = \"100 km\"", ref_2ft_in),
      "u.toml:3:12: freestream.altitude: found \"100 km\", expected a geometric altitude from -5000 m to "
      "86000 m (-16404 ft to 282152 ft), the range of the US 1976 atmosphere");
  EXPECT_NE(error_of("pressure = 101325\ntemperature = \"288 K\"", ref_2ft_in)
                .find("expected a static pressure with its unit"),
            std::string::npos);
  EXPECT_NE(error_of("pressure = \"-1 Pa\"\ntemperature = \"288 K\"", ref_2ft_in)
                .find("expected a positive static pressure"),
            std::string::npos);
  EXPECT_NE(error_of("pressure = \"1 atm\"\ntemperature = \"-300 degC\"", ref_2ft_in)
                .find("expected a positive absolute temperature"),
            std::string::npos);
}

TEST(FlowUnits, ADimensionalDeckNeedsAReferenceLengthAndAGridUnit) {
  EXPECT_EQ(error_of(altitude_20kft, ""),
            "u.toml:3:12: freestream.altitude: a dimensional free stream ([freestream] altitude) needs a "
            "[reference] table: length = the reference length L_ref with its unit (e.g. \"2 ft\") and "
            "grid_unit = the unit of the grid's numbers (e.g. \"in\")");
  EXPECT_NE(error_of(altitude_20kft, "[reference]\ngrid_unit = \"in\"")
                .find("reference.length: missing: a dimensional deck ([freestream] altitude) needs the "
                      "reference length L_ref with its unit"),
            std::string::npos);
  EXPECT_EQ(
      error_of(altitude_20kft, "[reference]\nlength = 2\ngrid_unit = \"in\""),
      "u.toml:5:10: reference.length: found 2, expected a reference length with its unit, e.g. \"2 ft\"");
  EXPECT_NE(error_of(altitude_20kft, "[reference]\nlength = \"2 ft\"")
                .find("reference.grid_unit: missing: a dimensional deck ([freestream] altitude) needs the "
                      "unit of the grid's numbers"),
            std::string::npos);
  EXPECT_NE(
      error_of(altitude_20kft, "[reference]\nlength = \"2 ft\"\ngrid_unit = \"furlong\"")
          .find("reference.grid_unit: found \"furlong\", expected a length unit (m, cm, mm, km, ft, in"),
      std::string::npos);
  EXPECT_NE(error_of(altitude_20kft, "[reference]\nlength = \"0 ft\"\ngrid_unit = \"in\"")
                .find("expected a positive reference length"),
            std::string::npos);
}

TEST(FlowUnits, ANonDimensionalDeckHasNoReferenceLength) {
  EXPECT_NE(error_of("", "[reference]\nlength = \"2 ft\"")
                .find("reference.length: found \"2 ft\", expected no [reference] length in a non-dimensional "
                      "deck"),
            std::string::npos);
}
