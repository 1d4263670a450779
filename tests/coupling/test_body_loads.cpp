// Body loads (coupling/body_loads.hpp, coupling/loads_history.hpp): the reduction over pieces, body
// axes, coefficients (thesis eq. 55-56), dimensional units, the loads history's columns and rows, and its
// cut back to a checkpoint's step on restart.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/quat.hpp"
#include "coupling/body_loads.hpp"
#include "coupling/loads_history.hpp"
#include "flow/gas.hpp"
#include "grid/generators.hpp"
#include "io/csv_table.hpp"
#include "test_files.hpp"

namespace freeflight::coupling {
namespace {

namespace fs = std::filesystem;

constexpr double gam = 1.4;

fs::path scratch(const std::string& name) { return test::scratch_dir("ff_test_body_loads_", name); }

void expect_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// Two boxes side by side, each with a wall on jmin; the first box's wall in body 0, the second's in
// body 1 and its jmax wall in body 0 as well. One rank owns both.
FlowBlockSet two_boxes() {
  FlowBlockSet set;
  std::vector<std::int64_t> cells;
  for (int b = 0; b < 2; ++b) {
    grid::BoxParams bp;
    bp.lo = {double(b), 0.0, 0.0};
    bp.hi = {double(b) + 1.0, 1.0, 0.5};
    bp.cells = {3, 2, 2};
    bp.index = b;
    flow::FlowBlock fb;
    fb.grid = grid::make_box(bp);
    const IndexBox all{{0, 0, 0}, bp.cells};
    fb.boundaries = {{flow::BcKind::tangent_wall, flow::Side::jmin, all, b}};
    if (b == 1) fb.boundaries.push_back({flow::BcKind::tangent_wall, flow::Side::jmax, all, 0});
    flow::initialise_block(fb, flow::freestream_primitive(0.5, 0.0, 0.0, gam), gam);
    for_each_index(fb.w.layout().with_ghosts(), [&](int i, int j, int k) {
      fb.w(i, j, k, flow::p_p) = 0.8 + 0.1 * fb.metrics.centroid(i, j, k).x;
    });
    set.local.push_back(std::move(fb));
    cells.push_back(12);
  }
  set.distribution = parallel::distribute_blocks(cells, 1, 0);
  return set;
}

TEST(BodyLoads, ReductionAddsThePiecesInOrder) {
  const FlowBlockSet set = two_boxes();
  const Vec3 pts[2] = {{0.5, 0.0, 0.0}, {1.0, 1.0, 1.0}};
  const std::vector<flow::WallLoads> l = reduce_body_loads(set, 2, 1.0 / gam, pts);
  ASSERT_EQ(l.size(), 2u);
  std::vector<flow::WallLoads> piece0(2), piece1(2);
  flow::accumulate_wall_loads(set.local[0], 1.0 / gam, pts, piece0);
  flow::accumulate_wall_loads(set.local[1], 1.0 / gam, pts, piece1);
  flow::WallLoads body0;
  body0 += piece0[0];
  body0 += piece1[0];
  EXPECT_EQ(l[0].force, body0.force);
  EXPECT_EQ(l[0].moment, body0.moment);
  EXPECT_EQ(l[1].force, piece1[1].force);
  EXPECT_DOUBLE_EQ(l[0].area, 1.0);  // two walls of 1 x 0.5
  // The jmin wall of box 1 at mean p = 0.8 + 0.15: pushed down by (p - p_ref) times its area.
  EXPECT_NEAR(l[1].force.y, -(0.95 - 1.0 / gam) * 0.5, 1e-14);
}

TEST(BodyLoads, BodyAxesAreTheTransposedAttitude) {
  // The body yawed 90 deg in C: its x axis along C's y.
  const Mat3 r = to_matrix(Quat::from_axis_angle({0, 0, 1}, M_PI / 2));
  const ForceMoment b = to_body_axes({{0.0, 2.0, 0.0}, {1.0, 0.0, 3.0}}, r);
  expect_near(b.force, {2.0, 0.0, 0.0}, 1e-15);
  expect_near(b.moment, {0.0, -1.0, 3.0}, 1e-15);
}

TEST(BodyLoads, CoefficientsUseTheDynamicPressureOfTheReferenceMach) {
  // Mach 2: q = 2 (rho_inf = a_inf = 1); A_ref 0.5, L_ref 0.25.
  const ForceMoment c = load_coefficients({{1.0, -2.0, 4.0}, {0.5, 0.25, -1.0}}, 2.0, 0.5, 0.25);
  expect_near(c.force, {1.0, -2.0, 4.0}, 1e-15);
  expect_near(c.moment, {2.0, 1.0, -4.0}, 1e-15);
  EXPECT_THROW(load_coefficients({}, 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(load_coefficients({}, 1.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(load_coefficients({}, 1.0, 1.0, -1.0), std::invalid_argument);
}

ReferenceScales sea_level() {
  ReferenceScales s;
  s.dimensional = true;
  s.length = 2.0;
  s.density = 1.225;
  s.speed_of_sound = 340.0;
  return s;
}

TEST(BodyLoads, DimensionalLoadsByTheReferenceScales) {
  const ForceMoment nd{{1.0, 0.0, -2.0}, {0.0, 3.0, 0.0}};
  const ReferenceScales s = sea_level();
  const double f = 1.225 * 340.0 * 340.0 * 4.0, m = f * 2.0;  // rho a^2 L^2, times L
  const ForceMoment si = dimensional_loads(nd, s, LoadUnits::si);
  expect_near(si.force, {f, 0.0, -2.0 * f}, 1e-9 * f);
  expect_near(si.moment, {0.0, 3.0 * m, 0.0}, 1e-9 * m);
  const ForceMoment imp = dimensional_loads(nd, s, LoadUnits::imperial);
  EXPECT_NEAR(imp.force.x, f / 4.4482216152605, 1e-9 * f);
  EXPECT_NEAR(imp.moment.y, 3.0 * m / (4.4482216152605 * 0.3048), 1e-9 * m);
  // A non-dimensional case keeps its numbers.
  EXPECT_EQ(dimensional_loads(nd, ReferenceScales{}, LoadUnits::imperial).force, nd.force);
}

TEST(LoadsHistory, ColumnsCarryTheirUnits) {
  const std::vector<std::string> nd = loads_columns(ReferenceScales{}, LoadUnits::si);
  const std::vector<std::string> expected_nd = {
      "step", "time",    "Fx_C",    "Fy_C",    "Fz_C",    "Mx_C",    "My_C",
      "Mz_C", "Fx_body", "Fy_body", "Fz_body", "Mx_body", "My_body", "Mz_body",
      "CX",   "CY",      "CZ",      "Cl",      "Cm",      "Cn",      "area"};
  EXPECT_EQ(nd, expected_nd);
  const std::vector<std::string> si = loads_columns(sea_level(), LoadUnits::si);
  EXPECT_EQ(si[2], "time_s");
  EXPECT_EQ(si[3], "Fx_C_N");
  EXPECT_EQ(si[6], "Mx_C_N_m");
  EXPECT_EQ(si[9], "Fx_body_N");
  const std::vector<std::string> imp = loads_columns(sea_level(), LoadUnits::imperial);
  EXPECT_EQ(imp[5], "Fz_C_lbf");
  EXPECT_EQ(imp[14], "Mz_body_ft_lbf");
  EXPECT_EQ(imp.size(), si.size());
}

TEST(LoadsHistory, RowHoldsBothAxesCoefficientsAndSeconds) {
  LoadsFormat f;
  f.scales = sea_level();
  f.mach_ref = 0.5;  // q = 0.125
  f.reference_area = 2.0;
  f.reference_length = 4.0;
  const Mat3 r = to_matrix(Quat::from_axis_angle({0, 0, 1}, M_PI / 2));
  const flow::WallLoads l{{0.0, 1.0, 0.0}, {0.0, 0.0, 2.0}, 7.5};
  const std::vector<double> row = loads_row(12, 0.5, l, r, f);
  const std::vector<std::string> cols = loads_columns(f.scales, f.units);
  ASSERT_EQ(row.size(), cols.size());
  const auto at = [&](const std::string& c) {
    return row[std::size_t(std::find(cols.begin(), cols.end(), c) - cols.begin())];
  };
  const double fs = f.scales.force(), ms = f.scales.moment();
  EXPECT_EQ(at("step"), 12.0);
  EXPECT_EQ(at("time"), 0.5);
  EXPECT_DOUBLE_EQ(at("time_s"), 0.5 * 2.0 / 340.0);
  EXPECT_DOUBLE_EQ(at("Fy_C_N"), fs);
  EXPECT_NEAR(at("Fx_body_N"), fs, 1e-12 * fs);
  EXPECT_NEAR(at("Fy_body_N"), 0.0, 1e-12 * fs);
  EXPECT_DOUBLE_EQ(at("Mz_body_N_m"), 2.0 * ms);
  EXPECT_NEAR(at("CX"), 1.0 / (0.125 * 2.0), 1e-13);
  EXPECT_NEAR(at("Cn"), 2.0 / (0.125 * 2.0 * 4.0), 1e-13);
  EXPECT_EQ(at("area"), 7.5);
}

TEST(LoadsHistory, RestartCutsBackToTheCheckpointStep) {
  const fs::path dir = scratch("restart");
  const fs::path file = loads_file(dir, "store");
  EXPECT_EQ(file.filename(), "loads_store.csv");
  LoadsFormat f;
  f.mach_ref = 0.8;
  const flow::WallLoads l{{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}, 1.0};
  {
    LoadsHistory h(file, f);
    for (long s = 1; s <= 5; ++s) h.write(s, 0.1 * double(s), l, Mat3::identity());
    h.close();
  }
  { std::ofstream(file, std::ios::app) << "6,0.6,1,2"; }  // torn by a kill
  const std::string before = test::slurp(file);
  {
    LoadsHistory h = LoadsHistory::resume(file, f, 3);
    h.write(4, 0.4, l, Mat3::identity());
    h.close();
  }
  const io::CsvData d = io::read_csv(file);
  ASSERT_EQ(d.rows.size(), 4u);
  for (long s = 0; s < 4; ++s) EXPECT_EQ(d.rows[std::size_t(s)][0], double(s + 1));
  // The rewritten file is the fresh run's up to step 4, byte for byte.
  const std::string after = test::slurp(file);
  EXPECT_EQ(after, before.substr(0, after.size()));

  // Another unit system than the file's, a missing file, and no row up to the step are refused.
  LoadsFormat dim = f;
  dim.scales = sea_level();
  EXPECT_THROW(LoadsHistory::resume(file, dim, 3), RunError);
  EXPECT_THROW(LoadsHistory::resume(dir / "none.csv", f, 3), RunError);
  { LoadsHistory h(dir / "empty.csv", f); }
  EXPECT_THROW(LoadsHistory::resume(dir / "empty.csv", f, 3), RunError);
  EXPECT_NO_THROW(LoadsHistory::resume(dir / "empty.csv", f, 0));
}

}  // namespace
}  // namespace freeflight::coupling
