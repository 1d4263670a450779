#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "motion/atmosphere.hpp"

using namespace freeflight;
using namespace freeflight::motion;

namespace {

// A reference table kept as the printed text, so that each value's printed precision is known.
struct TextTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    throw std::runtime_error("no column " + name);
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

TextTable read_table(const std::string& name) {
  const std::string path = std::string(FREEFLIGHT_REFERENCE_DIR) + "/atmosphere/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  TextTable t;
  std::string line;
  std::getline(in, line);
  t.columns = split(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(split(line));
  return t;
}

// Half a unit in the last printed digit of `text` ("1116.4505" -> 0.00005, "2.528E+3" -> 0.5): a value
// correctly rounded to that digit lies within this of the exact one.
double half_unit_in_last_place(const std::string& text) {
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

// Agreement to the last printed digit: |computed - printed| <= half a unit there. The slack of 1e-12
// relative covers only our own double round-off (a few ulps through pow/exp), never a wrong digit.
void expect_printed(double computed, const std::string& printed, const std::string& what) {
  const double value = std::stod(printed);
  const double tol = half_unit_in_last_place(printed) + 1e-12 * std::abs(value);
  EXPECT_LE(std::abs(computed - value), tol)
      << what << ": computed " << computed << ", printed " << printed << " (off by "
      << std::abs(computed - value) / (2 * half_unit_in_last_place(printed)) << " units in the last place)";
}

constexpr double ft = constants::foot;
constexpr double lbf = constants::pound_force;
constexpr double slug = constants::slug;
constexpr double psf = lbf / (ft * ft);             // Pa per lbf/ft^2
constexpr double slug_ft3 = slug / (ft * ft * ft);  // kg/m^3 per slug/ft^3
constexpr double slug_ft_s = lbf / (ft * ft);       // Pa s per slug/(ft s) = lbf s/ft^2
constexpr double rankine = 1.0 / 1.8;               // K per degree Rankine (exact)

}  // namespace

TEST(Us1976, MatchesComputedTableAtEveryRowToPrintedPrecision) {
  const TextTable t = read_table("us1976_computed_selected_altitudes.csv");
  ASSERT_GE(t.rows.size(), 11u);
  for (const auto& row : t.rows) {
    const double z = std::stod(row[t.column("alt_ft_geometric")]) * ft;
    const AtmosphereState s = us1976(z);
    const std::string at = "z = " + row[t.column("alt_ft_geometric")] + " ft, ";
    auto check = [&](const std::string& col, double computed) {
      expect_printed(computed, row[t.column(col)], at + col);
    };
    check("alt_m", z);
    check("H_geopotential_m", geopotential_altitude(z));
    check("T_K", s.temperature);
    check("p_Pa", s.pressure);
    check("rho_kg_m3", s.density);
    check("a_m_s", s.speed_of_sound);
    check("T_R", s.temperature / rankine);
    check("p_lbf_ft2", s.pressure / psf);
    check("rho_slug_ft3", s.density / slug_ft3);
    check("a_ft_s", s.speed_of_sound / ft);
  }
}

TEST(Us1976, MatchesPdasFourFigureTableAtEveryRowToPrintedPrecision) {
  const TextTable t = read_table("pdas_us1976_US_units_0-50kft.csv");
  ASSERT_GE(t.rows.size(), 12u);
  const AtmosphereState sl = us1976(0.0);
  for (const auto& row : t.rows) {
    const double z = std::stod(row[t.column("alt_kft")]) * 1000.0 * ft;
    const AtmosphereState s = us1976(z);
    const std::string at = "z = " + row[t.column("alt_kft")] + " kft, ";
    auto check = [&](const std::string& col, double computed) {
      expect_printed(computed, row[t.column(col)], at + col);
    };
    check("sigma", s.density / sl.density);
    check("delta", s.pressure / sl.pressure);
    check("theta", s.temperature / sl.temperature);
    check("T_R", s.temperature / rankine);
    check("p_lbf_ft2", s.pressure / psf);
    check("rho_slug_ft3", s.density / slug_ft3);
    check("a_ft_s", s.speed_of_sound / ft);
    check("mu_1e-6_slug_ft_s", s.dynamic_viscosity / slug_ft_s * 1e6);
    check("nu_ft2_s", s.dynamic_viscosity / s.density / (ft * ft));
  }
}

// The Standard's base pressures of its Table 4 at the layer boundaries (7 figures), reached through the
// geometric -> geopotential conversion and the layer search, just above each boundary.
TEST(Us1976, LayerBasePressuresMatchStandardTable) {
  const std::map<double, std::string> base = {{11000.0, "22632.06"}, {20000.0, "5474.889"},
                                              {32000.0, "868.0187"}, {47000.0, "110.9063"},
                                              {51000.0, "66.93887"}, {71000.0, "3.956420"}};
  for (const auto& [h, p] : base) {
    const double z = 6356766.0 * h / (6356766.0 - h);  // geometric altitude of geopotential H
    // Just above the boundary, so the upper layer is used; 1 um changes p by ~1e-10 relative.
    expect_printed(us1976(z + 1e-6).pressure, p, "base pressure at H = " + std::to_string(h));
  }
}

// At 86 km the Standard's Table I gives T = 186.87 K (kinetic, after the M/M0 = 0.999579 correction;
// the molecular-scale 186.946 K would fail), p = 0.37338 Pa, rho = 6.958e-6 kg/m^3.
TEST(Us1976, TopOfModelMatchesStandard) {
  const AtmosphereState s = us1976(86000.0);
  expect_printed(s.temperature, "186.87", "T(86 km)");
  expect_printed(s.pressure, "0.37338", "p(86 km)");
  expect_printed(s.density, "6.958E-6", "rho(86 km)");
}

TEST(Us1976, ContinuousAcrossLayerBoundaries) {
  // Each layer's formula, evaluated 1 mm either side of a boundary (p changes by < 4e-7
  // relative over those 2 mm), lands on the next layer's tabulated base within 1e-6 relative: the Standard
  // integrated with R*/M0 = 287.05287 where we use the rounded 287.0531, a drift of at most 4e-7 here.
  // A wrong gradient, base temperature or exponent is off by 1e-3 or more.
  for (double h : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
    const double z = 6356766.0 * h / (6356766.0 - h);
    const AtmosphereState lo = us1976(z - 1e-3), hi = us1976(z + 1e-3);
    EXPECT_NEAR(lo.pressure / hi.pressure, 1.0, 1e-6) << h;
    EXPECT_NEAR(lo.temperature / hi.temperature, 1.0, 1e-6) << h;
  }
}

TEST(Us1976, ThrowsOutsideRange) {
  EXPECT_THROW(us1976(86000.1), std::domain_error);
  EXPECT_THROW(us1976(-5000.1), std::domain_error);
  EXPECT_THROW(us1976(std::nan("")), std::domain_error);
  EXPECT_NO_THROW(us1976(0.0));
  EXPECT_NO_THROW(us1976(-5000.0));
}

TEST(Atmosphere, ConstantModelHoldsReleaseState) {
  const Atmosphere a{AtmosphereModel::constant, 6096.0};
  const AtmosphereState r = us1976(6096.0);
  const AtmosphereState s = a.at(100.0);
  EXPECT_EQ(s.density, r.density);
  EXPECT_EQ(s.speed_of_sound, r.speed_of_sound);
  const Atmosphere b{AtmosphereModel::us1976, 6096.0};
  EXPECT_EQ(b.at(100.0).density, us1976(100.0).density);
  EXPECT_GT(b.at(100.0).density, r.density);
}
