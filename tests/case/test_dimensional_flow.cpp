// The same flow case given non-dimensionally and dimensionally (Mach + altitude, the grid in inches, a
// reference length of 2 ft, so grid_scale = 1/24 and not 1): the runs agree in flow units, and the
// dimensional run's residual history gives its times in seconds.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "case/deck_table.hpp"
#include "case/flow_deck.hpp"
#include "core/constants.hpp"
#include "coupling/flow_run.hpp"
#include "grid/generators.hpp"
#include "grid/plot3d.hpp"
#include "motion/atmosphere.hpp"

using namespace freeflight;

namespace {

namespace fs = std::filesystem;

// A supersonic 15 deg ramp (coupling/flow_run's small ramp), translating and turning slowly, four BDF2
// steps. `freestream`, `reference` and `values` (the dimensional keys, as the deck writes them) fill it.
struct Values {
  std::string ramp;      // the generator and its lengths, or the grid file
  std::string dt;        // [time] dt
  std::string velocity;  // [block.motion]
  std::string rate;
  std::string point;
  std::string probe_start, probe_end;
};

std::string ramp_deck(std::string_view freestream, std::string_view reference, const Values& v) {
  return fmt::format(R"([case]
type = "flow"
name = "ramp"
[freestream]
mach = 2.0
alpha = "2 deg"
{}
{}
[[block]]
{}
  [[block.boundary]]
  kind = "farfield"
  face = "imin"
  [[block.boundary]]
  kind = "extrapolation"
  face = "imax"
  [[block.boundary]]
  kind = "tangent_wall"
  face = "jmin"
  [[block.boundary]]
  kind = "farfield"
  face = "jmax"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmin"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmax"
  [block.motion]
  velocity = {}
  rate = {}
  axis = [0, 0, 1]
  point = {}
[time]
integrator = "bdf2"
steps = 4
dt = {}
newton_iterations = 2
inner_iterations = 3
[output]
vtk = false
plot3d = false
  [[output.probe]]
  name = "line"
  start = {}
  end = {}
  count = 5
)",
                     freestream, reference, v.ramp, v.velocity, v.rate, v.point, v.dt, v.probe_start,
                     v.probe_end);
}

coupling::FlowConfig parse(const std::string& text) {
  const auto d = deck::Deck::parse(text, "ramp.toml");
  d->root().table("case").string("type");  // read by load_case before the flow sections
  return deck::parse_flow_case(d->root());
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_test_dimensional_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The residual history's header and rows.
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    return std::size_t(std::find(columns.begin(), columns.end(), name) - columns.begin());
  }
};
Csv read_csv(const fs::path& file) {
  std::ifstream in(file);
  Csv c;
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream s(line); std::getline(s, cell, ',');) c.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream s(line); std::getline(s, cell, ',');) row.push_back(std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

// The inputs agree to a few ulps (x* = x_in * (0.0254 / 0.6096) against x* written in L_ref, dt and
// speeds through a_inf and back), so the states agree to round-off amplified by four implicit steps:
// measured 7e-15 on states of order 1 to 4 (the energy); 1e-12 leaves two orders of margin and is far
// below any physical difference (a scale or unit slip moves them by order 1).
constexpr double round_off = 1e-12;

double largest_difference(const coupling::FlowResult& a, const coupling::FlowResult& b) {
  const LargeVector<double>& qa = a.blocks[0].q.storage();
  const LargeVector<double>& qb = b.blocks[0].q.storage();
  if (qa.size() != qb.size()) return INFINITY;
  double worst = 0.0;
  for (std::size_t i = 0; i < qa.size(); ++i) worst = std::max(worst, std::abs(qa[i] - qb[i]));
  return worst;
}

// The same states, and the same probe line (given in feet and inches in the dimensional deck).
void expect_same_flow(const coupling::FlowResult& a, const fs::path& dir_a, const coupling::FlowResult& b,
                      const fs::path& dir_b) {
  ASSERT_EQ(a.steps, 4);
  ASSERT_EQ(b.steps, 4);
  EXPECT_LT(largest_difference(a, b), round_off);
  const Csv pa = read_csv(dir_a / "line_000004.csv");
  const Csv pb = read_csv(dir_b / "line_000004.csv");
  ASSERT_EQ(pa.columns, pb.columns);
  ASSERT_EQ(pa.rows.size(), 5u);
  ASSERT_EQ(pb.rows.size(), 5u);
  for (std::size_t r = 0; r < pa.rows.size(); ++r)
    for (std::size_t c = 0; c < pa.columns.size(); ++c)
      EXPECT_NEAR(pb.rows[r][c], pa.rows[r][c], round_off) << pa.columns[c] << " at point " << r + 1;
}

std::string si(double v, std::string_view unit) { return fmt::format("\"{:.17g} {}\"", v, unit); }

}  // namespace

TEST(DimensionalFlow, MachAndAltitudeGiveTheNonDimensionalRunAndTimesInSeconds) {
  // Flow units: lengths in L_ref, dt* = 0.05, grid speed Mach 0.5, 0.05 rad per unit time.
  const std::string ramp = "generator = \"ramp\"\ncells = [24, 10, 2]\n";
  const Values nd{ramp + "upstream_length = 0.5\nramp_length = 1.5\nheight = 1.0\nspan = 0.1",
                  "0.05",
                  "[-0.5, 0, 0]",
                  "0.05",
                  "[0.5, 0.2, 0.05]",
                  "[-0.4, 0.6, 0.05]",
                  "[1.4, 0.6, 0.05]"};
  // The same in inches (grid units, 24 per L_ref = 2 ft) and SI, at the 20,000 ft state.
  const double l_ref = 2.0 * constants::foot;
  const double a = motion::us1976(20000.0 * constants::foot).speed_of_sound;
  const double t_ref = l_ref / a;
  const Values dim{ramp + "upstream_length = 12\nramp_length = 36\nheight = 24\nspan = 2.4",
                   si(0.05 * t_ref, "s"),
                   fmt::format("[{}, \"0 m/s\", \"0 m/s\"]", si(-0.5 * a, "m/s")),
                   si(0.05 / t_ref, "rad/s"),
                   "[12, 4.8, 1.2]",
                   "[\"-0.8 ft\", \"1.2 ft\", \"1.2 in\"]",
                   "[33.6, 14.4, 1.2]"};
  const coupling::FlowConfig cn = parse(ramp_deck("", "", nd));
  const coupling::FlowConfig cd =
      parse(ramp_deck("altitude = \"20000 ft\"", "[reference]\nlength = \"2 ft\"\ngrid_unit = \"in\"", dim));
  ASSERT_TRUE(cd.scales.dimensional);
  ASSERT_NE(cd.grid_scale, 1.0);
  EXPECT_EQ(cn.grid_scale, 1.0);
  EXPECT_NEAR(cd.time.controls.dt, 0.05, 1e-16);
  EXPECT_NEAR(cd.blocks[0].motion.velocity.x, -0.5, 1e-16);
  EXPECT_NEAR(cd.blocks[0].motion.omega.z, 0.05, 1e-17);
  EXPECT_NEAR(cd.blocks[0].motion.point.y, 0.2, 1e-16);
  EXPECT_NEAR(cd.output.probes[0].start.x, -0.4, 1e-16);
  EXPECT_NEAR(cd.output.probes[0].end.x, 1.4, 1e-15);

  // The check summary and the run log state the scales (the 1976 state at 20,000 ft, L_ref = 0.6096 m).
  const std::string summary = coupling::summarize(cd);
  EXPECT_NE(summary.find("scales: rho_inf 0.653118 kg/m^3, a_inf 316.056 m/s, p_inf 46600.7 Pa, T_inf "
                         "248.564 K, L_ref 0.6096 m, q_inf 130482 Pa, free-stream velocity 632.112 m/s, "
                         "time unit L_ref/a_inf 0.00192877 s; grid unit 0.0254 m"),
            std::string::npos)
      << summary;
  EXPECT_EQ(coupling::summarize(cn).find("scales:"), std::string::npos);

  coupling::RunContext xn, xd;
  xn.output_dir = fresh_dir("nondimensional");
  xd.output_dir = fresh_dir("dimensional");
  const coupling::FlowResult rn = coupling::run_flow(cn, xn);
  const coupling::FlowResult rd = coupling::run_flow(cd, xd);

  expect_same_flow(rn, xn.output_dir, rd, xd.output_dir);
  std::cout << "largest difference of the conserved variables: " << largest_difference(rn, rd) << "\n";

  // The history: t* in `time` for both, the seconds in `time_s` for the dimensional run only.
  const Csv hn = read_csv(xn.output_dir / "residuals.csv");
  const Csv hd = read_csv(xd.output_dir / "residuals.csv");
  EXPECT_EQ(hn.column("time_s"), hn.columns.size());
  ASSERT_LT(hd.column("time_s"), hd.columns.size());
  ASSERT_EQ(hd.rows.size(), 4u);
  for (std::size_t r = 0; r < hd.rows.size(); ++r) {
    const double t_star = hd.rows[r][hd.column("time")];
    EXPECT_NEAR(t_star, hn.rows[r][hn.column("time")], 1e-14);
    // t = t* L_ref / a_inf (0.05 (r + 1) x 1.93 ms), as the CSV's 17 digits write it.
    EXPECT_NEAR(hd.rows[r][hd.column("time_s")], t_star * l_ref / a, 1e-15 * t_star * t_ref);
    EXPECT_NEAR(hd.rows[r][hd.column("time_s")], 0.05 * double(r + 1) * t_ref, 1e-13 * t_ref);
  }

  // The same grid read from a Plot3D file in inches: read grids are scaled as generated ones are.
  grid::RampParams inches;
  inches.cells = {24, 10, 2};
  inches.upstream_length = 12.0;
  inches.ramp_length = 36.0;
  inches.height = 24.0;
  inches.span = 2.4;
  const fs::path file = xd.output_dir.parent_path() / "ff_test_dimensional_ramp_in.xyz";
  const std::vector<grid::StructuredBlock> g{grid::make_ramp(inches)};
  grid::write_plot3d_grid(file, g, grid::Plot3dFormat{});
  Values from_file = dim;
  from_file.ramp = fmt::format("generator = \"plot3d\"\nfile = \"{}\"", file.string());
  const coupling::FlowConfig cf = parse(
      ramp_deck("altitude = \"20000 ft\"", "[reference]\nlength = \"2 ft\"\ngrid_unit = \"in\"", from_file));
  coupling::RunContext xf;
  xf.output_dir = fresh_dir("plot3d");
  const coupling::FlowResult rf = coupling::run_flow(cf, xf);
  expect_same_flow(rn, xn.output_dir, rf, xf.output_dir);
  fs::remove(file);
}

// The same ramp as a [[body]] whose wall carries the loads: the non-dimensional run's loads history and
// the dimensional runs' (SI and imperial) hold the same loads, converted by the reference scales
// (F = F* rho_inf a_inf^2 L_ref^2, M = M* ... L_ref^3) and by the pound-force and foot (lbf = 4.4482216152605
// N, ft lbf = 1.3558179483314004 N m), and identical coefficients.
TEST(DimensionalFlow, LoadsComeOutInNewtonsAndPoundsByTheReferenceScales) {
  const std::string ramp = "generator = \"ramp\"\ncells = [24, 10, 2]\n";
  auto as_body = [](std::string deck, std::string_view load_units) {
    const std::string old = "  [block.motion]\n";
    deck.replace(deck.find(old), old.size(),
                 "[[body]]\nname = \"ramp\"\nblocks = [1]\nreference_area = 0.1\n  [body.motion]\n  kind = "
                 "\"constant\"\n");
    if (!load_units.empty())
      deck.replace(deck.find("[output]\n"), 9, fmt::format("[output]\nload_units = \"{}\"\n", load_units));
    return deck;
  };
  const Values nd{ramp + "upstream_length = 0.5\nramp_length = 1.5\nheight = 1.0\nspan = 0.1",
                  "0.05",
                  "[-0.5, 0, 0]",
                  "0.05",
                  "[0.5, 0.2, 0.05]",
                  "[-0.4, 0.6, 0.05]",
                  "[1.4, 0.6, 0.05]"};
  const double l_ref = 2.0 * constants::foot;
  const double a = motion::us1976(20000.0 * constants::foot).speed_of_sound;
  const double t_ref = l_ref / a;
  Values dim{ramp + "upstream_length = 12\nramp_length = 36\nheight = 24\nspan = 2.4",
             si(0.05 * t_ref, "s"),
             fmt::format("[{}, \"0 m/s\", \"0 m/s\"]", si(-0.5 * a, "m/s")),
             si(0.05 / t_ref, "rad/s"),
             "[12, 4.8, 1.2]",
             "[\"-0.8 ft\", \"1.2 ft\", \"1.2 in\"]",
             "[33.6, 14.4, 1.2]"};
  const std::string free = "altitude = \"20000 ft\"",
                    ref = "[reference]\nlength = \"2 ft\"\ngrid_unit = \"in\"";
  const coupling::FlowConfig cn = parse(as_body(ramp_deck("", "", nd), ""));
  // The reference area in the dimensional deck: 0.1 L_ref^2 = 57.6 in^2.
  std::string dim_deck = as_body(ramp_deck(free, ref, dim), "si");
  dim_deck.replace(dim_deck.find("reference_area = 0.1"), 20, "reference_area = \"57.6 in^2\"");
  const coupling::FlowConfig cs = parse(dim_deck);
  std::string imp_deck = as_body(ramp_deck(free, ref, dim), "imperial");
  imp_deck.replace(imp_deck.find("reference_area = 0.1"), 20, "reference_area = \"57.6 in^2\"");
  const coupling::FlowConfig ci = parse(imp_deck);
  ASSERT_EQ(cs.bodies.size(), 1u);
  EXPECT_NEAR(cs.bodies[0].reference_area, 0.1, 1e-15);

  coupling::RunContext xn, xs, xi;
  xn.output_dir = fresh_dir("loads_nd");
  xs.output_dir = fresh_dir("loads_si");
  xi.output_dir = fresh_dir("loads_imperial");
  coupling::run_flow(cn, xn);
  coupling::run_flow(cs, xs);
  coupling::run_flow(ci, xi);
  const Csv ln = read_csv(xn.output_dir / "loads_ramp.csv");
  const Csv ls = read_csv(xs.output_dir / "loads_ramp.csv");
  const Csv li = read_csv(xi.output_dir / "loads_ramp.csv");
  ASSERT_EQ(ln.rows.size(), 4u);
  ASSERT_EQ(ls.rows.size(), 4u);
  ASSERT_EQ(li.rows.size(), 4u);
  const ReferenceScales& s = cs.scales;
  const double lbf = 4.4482216152605, ft_lbf = 1.3558179483314004;
  double largest = 0.0;
  for (std::size_t r = 0; r < 4; ++r) {
    for (const char* f : {"Fx_C", "Fy_C", "Fz_C", "Fx_body", "Fy_body"}) {
      const double nd_value = ln.rows[r][ln.column(f)];
      largest = std::max(largest, std::abs(nd_value));
      const double tol = 1e-11 * s.force();  // the states' round-off (1e-12, above) on loads of order 0.1
      EXPECT_NEAR(ls.rows[r][ls.column(std::string(f) + "_N")], nd_value * s.force(), tol) << f;
      EXPECT_NEAR(li.rows[r][li.column(std::string(f) + "_lbf")], nd_value * s.force() / lbf, tol / lbf) << f;
    }
    for (const char* m : {"Mx_C", "My_C", "Mz_C", "Mz_body"}) {
      const double nd_value = ln.rows[r][ln.column(m)];
      const double tol = 1e-11 * s.moment();
      EXPECT_NEAR(ls.rows[r][ls.column(std::string(m) + "_N_m")], nd_value * s.moment(), tol) << m;
      EXPECT_NEAR(li.rows[r][li.column(std::string(m) + "_ft_lbf")], nd_value * s.moment() / ft_lbf,
                  tol / ft_lbf)
          << m;
    }
    for (const char* c : {"CX", "CY", "Cn"})
      EXPECT_NEAR(ls.rows[r][ls.column(c)], ln.rows[r][ln.column(c)], 1e-10) << c;
    EXPECT_NEAR(ls.rows[r][ls.column("time_s")], 0.05 * double(r + 1) * t_ref, 1e-13 * t_ref);
  }
  EXPECT_GT(largest, 1e-3);  // the ramp's wall does carry a load
}
