// What the flow run's output files say, read back the way third-party readers read them: the Plot3D q
// header as VTK's vtkMultiBlockPLOT3DReader uses it, one cell-centre grid per snapshot on a moving grid,
// probes that find only points inside a block, and the wall-surface table.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "core/error.hpp"
#include "core/freestream_direction.hpp"
#include "coupling/flow_output.hpp"
#include "coupling/flow_run.hpp"
#include "flow/gas.hpp"
#include "flow/grid_motion.hpp"
#include "grid/generators.hpp"
#include "grid/metrics.hpp"
#include "grid/plot3d.hpp"
#include "io/csv_table.hpp"
#include "test_files.hpp"

namespace freeflight::coupling {
namespace {

using test::slurp;

namespace fs = std::filesystem;

constexpr double pi = 3.14159265358979323846;

fs::path fresh_dir(const std::string& name) { return test::scratch_dir("ff_test_flow_output_", name); }

// The Mach 2 ramp of examples/ramp (15 deg, supersonic inflow, wall below, extrapolation above and
// behind), coarse, with the stream given by `mach` and the grid speed `grid_velocity`.
FlowConfig ramp_case(std::array<int, 3> cells, double mach, Vec3 grid_velocity) {
  FlowConfig cfg;
  cfg.title = "ramp";
  cfg.freestream.mach = mach;
  FlowBlockConfig b;
  b.source = BlockSource::ramp;
  b.ramp.cells = cells;
  b.ramp.span = 0.1;
  const IndexBox all{{0, 0, 0}, cells};
  using flow::BcKind;
  using flow::Side;
  b.boundaries = {{BcKind::supersonic_inflow, Side::imin, all}, {BcKind::extrapolation, Side::imax, all},
                  {BcKind::tangent_wall, Side::jmin, all},      {BcKind::extrapolation, Side::jmax, all},
                  {BcKind::symmetry, Side::kmin, all},          {BcKind::symmetry, Side::kmax, all}};
  b.motion.velocity = grid_velocity;
  cfg.blocks.push_back(b);
  cfg.numerics.limiter = flow::Limiter::van_albada;
  cfg.time.integrator = flow::Integrator::steady;
  cfg.time.controls.cfl = 10.0;
  cfg.time.controls.inner = 4;
  cfg.time.schedule.resize(2);
  cfg.time.schedule[0].at_step = 20;
  cfg.time.schedule[0].cfl = 40.0;
  cfg.time.schedule[1].at_step = 60;
  cfg.time.schedule[1].cfl = 200.0;
  cfg.time.steps = 600;
  cfg.time.residual_orders = 6;
  return cfg;
}

// ---- A Plot3D q reader doing what vtkMultiBlockPLOT3DReader does (VTK 9, IO/Parallel and
// IO/Geometry): per block it reads the header record (fsmach, alpha, re, time) into "Properties" and
// appends its own Gamma (default 1.4) as Properties[4]; then
//   p  = (Gamma - 1) (e - rho |m / rho|^2 / 2)            (ComputePressureFunctor)
//   Cp = (p - 1 / Properties[4]) / (fsmach^2 / 2)        (ComputePressureCoefficientFunctor: rho_inf = 1,
//                                                          c_inf = 1, so p_inf = 1 / gamma, V_inf = fsmach)
//   M  = |m / rho| / sqrt(Gamma (Gamma - 1) (e / rho - |m / rho|^2 / 2))   (ComputeMachNumberFunctor)
struct QBlock {
  std::array<int, 3> dims{};
  double fsmach = 0, alpha = 0, re = 0, time = 0;
  std::vector<double> rho, mx, my, mz, e;
};

class FortranReader {
 public:
  explicit FortranReader(const fs::path& p) : m_data(slurp(p)) {}
  template <class T>
  std::vector<T> record() {
    std::uint32_t n = 0, tail = 0;
    std::memcpy(&n, m_data.data() + m_pos, 4);
    std::vector<T> v(n / sizeof(T));
    std::memcpy(v.data(), m_data.data() + m_pos + 4, n);
    std::memcpy(&tail, m_data.data() + m_pos + 4 + n, 4);
    EXPECT_EQ(n, tail);
    m_pos += 8 + n;
    return v;
  }
  bool at_end() const { return m_pos == m_data.size(); }

 private:
  std::string m_data;
  std::size_t m_pos = 0;
};

std::vector<QBlock> read_q(const fs::path& file) {
  FortranReader r(file);
  const int nb = r.record<std::int32_t>().at(0);
  const std::vector<std::int32_t> dims = r.record<std::int32_t>();
  std::vector<QBlock> blocks(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    QBlock& q = blocks[std::size_t(b)];
    for (int d = 0; d < 3; ++d) q.dims[std::size_t(d)] = dims[std::size_t(3 * b + d)];
    const std::vector<double> h = r.record<double>();
    EXPECT_EQ(h.size(), 4u);
    q.fsmach = h[0];
    q.alpha = h[1];
    q.re = h[2];
    q.time = h[3];
    const std::vector<double> v = r.record<double>();
    const std::size_t n = std::size_t(q.dims[0]) * std::size_t(q.dims[1]) * std::size_t(q.dims[2]);
    EXPECT_EQ(v.size(), 5 * n);
    q.rho.assign(v.begin(), v.begin() + std::ptrdiff_t(n));
    q.mx.assign(v.begin() + std::ptrdiff_t(n), v.begin() + std::ptrdiff_t(2 * n));
    q.my.assign(v.begin() + std::ptrdiff_t(2 * n), v.begin() + std::ptrdiff_t(3 * n));
    q.mz.assign(v.begin() + std::ptrdiff_t(3 * n), v.begin() + std::ptrdiff_t(4 * n));
    q.e.assign(v.begin() + std::ptrdiff_t(4 * n), v.end());
  }
  EXPECT_TRUE(r.at_end());
  return blocks;
}

constexpr double vtk_gamma = 1.4;  // vtkMultiBlockPLOT3DReader's default Gamma, also freeflight's

double vtk_pressure(const QBlock& q, std::size_t m) {
  const double d = q.rho[m];
  const double u = q.mx[m] / d, v = q.my[m] / d, w = q.mz[m] / d;
  return (vtk_gamma - 1.0) * (q.e[m] - 0.5 * d * (u * u + v * v + w * w));
}
double vtk_cp(const QBlock& q, std::size_t m) {
  return (vtk_pressure(q, m) - 1.0 / vtk_gamma) / (0.5 * q.fsmach * q.fsmach);
}

double vtk_mach(const QBlock& q, std::size_t m) {
  const double d = q.rho[m];
  const double u = q.mx[m] / d, v = q.my[m] / d, w = q.mz[m] / d, v2 = u * u + v * v + w * w;
  return std::sqrt(v2 / (vtk_gamma * (vtk_gamma - 1.0) * (q.e[m] / d - 0.5 * v2)));
}

// The weak oblique shock of a wedge of half-angle theta at Mach m: the wave angle by bisection of the
// theta-beta-M relation between the Mach angle and the detachment side, and Cp behind it.
double oblique_shock_cp(double m, double theta, double gamma) {
  const auto deflection = [&](double beta) {
    const double s2 = m * m * std::sin(beta) * std::sin(beta);
    return std::atan(2.0 / std::tan(beta) * (s2 - 1.0) / (m * m * (gamma + std::cos(2.0 * beta)) + 2.0));
  };
  double lo = std::asin(1.0 / m), hi = lo;
  // The weak branch rises monotonically from the Mach angle to the maximum deflection.
  while (deflection(hi + 1e-3) > deflection(hi) && hi < pi / 2) hi += 1e-3;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (deflection(mid) < theta ? lo : hi) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  const double s2 = m * m * std::sin(beta) * std::sin(beta);
  const double p_ratio = 1.0 + 2.0 * gamma / (gamma + 1.0) * (s2 - 1.0);
  return (p_ratio - 1.0) * 2.0 / (gamma * m * m);
}

}  // namespace

// The q header of each block holds the free stream relative to that block's grid: Mach |V - x_t| and
// alpha in degrees (Plot3D's convention), not the inertial Mach and alpha in radians.
TEST(FlowOutput, Plot3dQHeaderHoldsTheRelativeMachAndAlphaInDegrees) {
  FlowConfig cfg = ramp_case({12, 6, 2}, 1.5, {-0.5, 0.2, 0.0});
  cfg.freestream.alpha = 3.0 * pi / 180.0;
  cfg.time.steps = 1;
  RunContext ctx;
  ctx.output_dir = fresh_dir("header");
  run_flow(cfg, ctx);
  const std::vector<QBlock> q = read_q(ctx.output_dir / "flow_000001.q");
  ASSERT_EQ(q.size(), 1u);
  const Vec3 rel = 1.5 * freestream_direction(cfg.freestream.alpha, 0.0) - Vec3{-0.5, 0.2, 0.0};
  EXPECT_NEAR(q[0].fsmach, norm(rel), 1e-15);
  EXPECT_NEAR(q[0].alpha, std::atan2(rel.y, rel.x) * 180.0 / pi, 1e-13);
  EXPECT_EQ(q[0].re, 0.0);
  EXPECT_EQ(q[0].time, 0.0);  // steady: local time steps, no physical time
  // On a fixed grid it is the deck's Mach and alpha in degrees.
  const RelativeFreestream still = relative_freestream(2.0 * freestream_direction(0.1, 0.0), {});
  EXPECT_DOUBLE_EQ(still.mach, 2.0);
  EXPECT_NEAR(still.alpha_deg, 0.1 * 180.0 / pi, 1e-13);
}

// The whole chain as a user meets it: Mach 1.5 air and a grid moving at -0.5 (a Mach 2 stream over the
// ramp in the grid's frame), converged; the q file read back with VTK's formulas gives the exact
// oblique-shock Cp behind the shock. With the inertial Mach in the header VTK's Cp would be
// (2 / 1.5)^2 = 1.78 times too large.
TEST(FlowOutput, VtkReaderCpBehindTheRampShockIsTheExactObliqueShockCp) {
  const std::array<int, 3> cells{80, 20, 2};
  FlowConfig cfg = ramp_case(cells, 1.5, {-0.5, 0.0, 0.0});
  RunContext ctx;
  ctx.output_dir = fresh_dir("vtk_cp");
  const FlowResult r = run_flow(cfg, ctx);
  ASSERT_LT(r.residual_drop, 1e-6) << r.steps;
  const std::string name = fmt::format("flow_{:06d}", r.steps);
  const std::vector<QBlock> q = read_q(ctx.output_dir / (name + ".q"));
  const grid::Plot3dGrid centres = grid::read_plot3d(ctx.output_dir / "flow_cells.xyz");
  ASSERT_EQ(q.size(), 1u);
  ASSERT_EQ(centres.blocks.size(), 1u);
  ASSERT_EQ(q[0].dims, cells);
  EXPECT_DOUBLE_EQ(q[0].fsmach, 2.0);
  const double theta = grid::RampParams{}.angle;
  const double exact = oblique_shock_cp(2.0, theta, vtk_gamma);
  EXPECT_NEAR(exact, 0.42668, 5e-5);  // p2/p1 = 2.1947 (examples/ramp/ramp.toml)
  // Behind the shock: over the ramp, from 0.6 to 1.2 downstream of the corner, in the lower half of the
  // wedge between the wall and the exact shock (beta = 45.34 deg), clear of the smeared shock and of the
  // overshoot in the first cells behind it.
  const double beta = 45.34 * pi / 180.0;
  int behind = 0, upstream = 0;
  double worst = 0.0;
  const grid::Plot3dGridBlock& c = centres.blocks[0];
  for (std::size_t m = 0; m < c.x.size(); ++m) {
    const double x = c.x[m], y = c.y[m];
    if (x < -0.1 && y > 0.2) {
      // The undisturbed stream (to the 1e-6 residual drop): Cp 0, and VTK's derived Mach is the relative
      // one.
      EXPECT_NEAR(vtk_cp(q[0], m), 0.0, 1e-5);
      EXPECT_NEAR(vtk_mach(q[0], m), 2.0, 1e-5);
      ++upstream;
    }
    if (x < 0.6 || x > 1.2) continue;
    const double wall = x * std::tan(theta), shock = x * std::tan(beta);
    if (y > wall + 0.5 * (shock - wall)) continue;
    worst = std::max(worst, std::abs(vtk_cp(q[0], m) - exact));
    ++behind;
  }
  EXPECT_GT(upstream, 20);
  EXPECT_GT(behind, 50);
  // The converged second-order solution holds the uniform post-shock state to 0.5 % there (0.426 to
  // 0.429 on this 80 x 20 grid); 1 % is the bound.
  EXPECT_LT(worst, 0.01 * exact) << "exact " << exact;
}

namespace {

// The values of the appended raw array `name` of a .vts file (UInt64 byte count, then the data).
std::vector<double> vts_array(const std::string& file, const std::string& name) {
  std::smatch m;
  const std::regex re("Name=\"" + name +
                      "\" NumberOfComponents=\"[0-9]\" format=\"appended\" offset=\"([0-9]+)\"");
  EXPECT_TRUE(std::regex_search(file, m, re)) << name;
  const std::size_t base = file.find('_', file.find("<AppendedData encoding=\"raw\">")) + 1;
  const std::size_t offset = base + std::stoull(m[1]);
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, file.data() + offset, 8);
  std::vector<double> v(bytes / 8);
  std::memcpy(v.data(), file.data() + offset + 8, bytes);
  return v;
}

}  // namespace

// A rotating grid: each snapshot's q file has its own cell-centre grid file, holding the centres where
// they were at that time (t = 0 centres turned by omega t about the axis point), and each .vts piece its
// own vertices; no shared `flow_cells.xyz` that the last output would overwrite.
TEST(FlowOutput, MovingGridWritesItsGeometryWithEachSnapshot) {
  FlowConfig cfg = ramp_case({12, 6, 2}, 1.5, {-0.5, 0.0, 0.0});
  flow::GridMotion& motion = cfg.blocks[0].motion;
  motion.omega = {0.0, 0.0, 0.4};
  motion.point = {0.5, 0.2, 0.05};
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.controls.dt = 0.05;
  cfg.time.controls.newton = 2;
  cfg.time.steps = 6;
  cfg.time.residual_orders = 0.0;
  cfg.output.at_steps = {3};
  RunContext ctx;
  ctx.output_dir = fresh_dir("moving");
  run_flow(cfg, ctx);
  EXPECT_FALSE(fs::exists(ctx.output_dir / "flow_cells.xyz"));

  const grid::StructuredBlock b0 = grid::make_ramp(cfg.blocks[0].ramp);
  const grid::BlockMetrics m0 = grid::compute_metrics(b0);
  std::vector<std::vector<double>> points;
  for (const long step : {3L, 6L}) {
    const double t = double(step) * cfg.time.controls.dt;
    const Mat3 r = flow::rotation_matrix(motion.omega, t);
    const std::string name = fmt::format("flow_{:06d}", step);
    const grid::Plot3dGrid g = grid::read_plot3d(ctx.output_dir / (name + "_cells.xyz"));
    ASSERT_EQ(g.blocks.size(), 1u);
    ASSERT_EQ(read_q(ctx.output_dir / (name + ".q"))[0].dims, g.blocks[0].dims);
    std::size_t m = 0;
    double worst = 0.0;
    for_each_index(b0.cell_box(), [&](int i, int j, int k) {
      const Vec3 expected = r * (m0.centroid(i, j, k) - motion.point) + motion.point;
      worst = std::max(worst, norm(Vec3{g.blocks[0].x[m], g.blocks[0].y[m], g.blocks[0].z[m]} - expected));
      ++m;
    });
    // Rotating the vertices and recomputing the centroids is a rigid motion to round-off.
    EXPECT_LT(worst, 1e-13) << step;
    // The .vts piece: the block's interior vertices at that time, i fastest.
    const std::vector<double> pts = vts_array(slurp(ctx.output_dir / name / (name + "_0.vts")), "Points");
    ASSERT_EQ(pts.size(), std::size_t(3 * b0.vertex_box().count()));
    double worst_v = 0.0;
    m = 0;
    for_each_index(b0.vertex_box(), [&](int i, int j, int k) {
      const Vec3 expected = r * (b0.vertex(i, j, k) - motion.point) + motion.point;
      worst_v = std::max(worst_v, norm(Vec3{pts[m], pts[m + 1], pts[m + 2]} - expected));
      m += 3;
    });
    EXPECT_LT(worst_v, 1e-13) << step;
    points.push_back(pts);
  }
  EXPECT_NE(points[0], points[1]);
}

// The relative fields are taken against the background grid, V - V_C, on every block (DESIGN.md "Flow
// solver": a block's own grid speed x_t = V_C + omega x (x - point) would make them jump across an
// overlap with a rotating store grid). A uniform stream over a box that translates and turns: the probe
// reads the relative velocity V_inf - V_C and its Mach number at every point, where V - x_t differs by
// omega x r (up to 0.4 x 0.5 = 0.2 here). V_C of this deck is its block's [block.motion] velocity.
TEST(FlowOutput, RelativeFieldsOfARotatingBlockAreTakenAgainstTheFrameVelocity) {
  FlowConfig cfg;
  cfg.title = "turning box";
  cfg.freestream.mach = 0.7;
  cfg.freestream.alpha = 4.0 * pi / 180.0;
  FlowBlockConfig b;
  b.source = BlockSource::box;
  b.box.cells = {6, 5, 4};
  for (int s = 0; s < 6; ++s)
    b.boundaries.push_back(
        {flow::BcKind::farfield, static_cast<flow::Side>(s), IndexBox{{0, 0, 0}, b.box.cells}});
  b.motion.velocity = {-0.3, 0.1, 0.0};
  b.motion.omega = {0.0, 0.0, 0.4};
  b.motion.point = {0.5, 0.5, 0.5};
  cfg.blocks.push_back(b);
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.controls.dt = 0.05;
  cfg.time.controls.newton = 2;
  cfg.time.steps = 3;
  cfg.output.vtk = false;
  cfg.output.plot3d = false;
  cfg.output.probes = {{"line", {0.05, 0.05, 0.5}, {0.95, 0.95, 0.5}, 7}};
  RunContext ctx;
  ctx.output_dir = fresh_dir("frame_velocity");
  run_flow(cfg, ctx);
  const io::CsvData d = io::read_csv(ctx.output_dir / "line_000003.csv");
  ASSERT_EQ(d.rows.size(), 7u);
  const Vec3 v_inf = 0.7 * freestream_direction(cfg.freestream.alpha, 0.0);
  const Vec3 rel = v_inf - b.motion.velocity;
  for (const auto& row : d.rows) {
    ASSERT_EQ(row[std::size_t(d.column("found"))], 1.0);
    const Vec3 vr{row[std::size_t(d.column("velocity_relative_x"))],
                  row[std::size_t(d.column("velocity_relative_y"))],
                  row[std::size_t(d.column("velocity_relative_z"))]};
    // The free stream is preserved to round-off on the moving grid (verification/freestream: 1e-12 over
    // 50 steps); the interpolation of a uniform field adds round-off only.
    EXPECT_LT(norm(vr - rel), 1e-12);
    EXPECT_NEAR(row[std::size_t(d.column("mach_relative"))], norm(rel), 1e-12);
  }
}

// Probes: a point below the ramp wall lies in no cell of the block (before, the dual cells of centroids
// through the ghost layer reached there and the probe said found = 1 with ghost values); a point
// outside the box is not found; a point exactly on a block face, inside or at the wall, is.
TEST(FlowOutput, ProbesFindOnlyPointsInsideABlock) {
  FlowConfig cfg = ramp_case({20, 8, 2}, 2.0, {});
  cfg.time.steps = 2;
  const double tan15 = std::tan(grid::RampParams{}.angle);
  cfg.output.probes = {{"below", {0.5, 0.5 * tan15 - 0.01, 0.05}, {1.0, tan15 - 0.01, 0.05}, 5},
                       {"outside", {-0.6, 0.5, 0.05}, {0.5, 0.5, 0.3}, 2},
                       {"faces", {-0.5, 0.5, 0.05}, {0.5, 0.5 * tan15, 0.0}, 2},
                       {"above", {0.5, 0.5 * tan15 + 0.01, 0.05}, {1.0, tan15 + 0.01, 0.05}, 5}};
  RunContext ctx;
  ctx.output_dir = fresh_dir("probes");
  run_flow(cfg, ctx);
  const auto found = [&](const std::string& probe) {
    const io::CsvData d = io::read_csv(ctx.output_dir / (probe + "_000002.csv"));
    std::vector<double> f;
    for (const auto& row : d.rows) {
      f.push_back(row[std::size_t(d.column("found"))]);
      const double p = row[std::size_t(d.column("pressure"))];
      EXPECT_EQ(std::isnan(p), f.back() == 0.0) << probe;
    }
    return f;
  };
  EXPECT_EQ(found("below"), std::vector<double>(5, 0.0));
  EXPECT_EQ(found("outside"), std::vector<double>(2, 0.0));
  // The inlet face (x = -0.5), and a point on the wall on the kmin face.
  EXPECT_EQ(found("faces"), std::vector<double>(2, 1.0));
  EXPECT_EQ(found("above"), std::vector<double>(5, 1.0));
}

// The wall-surface table: one row per tangent-wall face, on the wall, with p, cp and the relative Mach
// of the face; on the uniform start (one step of a Mach 2 stream) the flat part upstream of the corner
// has the free-stream values and the ramp part the compression that starts there.
TEST(FlowOutput, WallSurfaceTableFollowsTheWall) {
  const std::array<int, 3> cells{20, 8, 2};
  FlowConfig cfg = ramp_case(cells, 1.5, {-0.5, 0.0, 0.0});
  cfg.time.steps = 1;
  RunContext ctx;
  ctx.output_dir = fresh_dir("wall");
  run_flow(cfg, ctx);
  const io::CsvData d = io::read_csv(ctx.output_dir / "wall_surface_000001.csv");
  ASSERT_EQ(d.columns, wall_surface_columns());
  ASSERT_EQ(d.rows.size(), std::size_t(cells[0] * cells[2]));
  const double tan15 = std::tan(grid::RampParams{}.angle);
  const auto col = [&](const std::vector<double>& row, const char* c) {
    return row[std::size_t(d.column(c))];
  };
  int flat = 0;
  for (const auto& row : d.rows) {
    const double x = col(row, "x"), y = col(row, "y");
    EXPECT_EQ(col(row, "block"), 1.0);
    EXPECT_EQ(col(row, "j"), 1.0);
    // On the surface, its normal into the fluid.
    EXPECT_NEAR(y, x > 0 ? x * tan15 : 0.0, 1e-12);
    const Vec3 n{col(row, "nx"), col(row, "ny"), col(row, "nz")};
    const Vec3 expected_n =
        x > 0 ? Vec3{-std::sin(grid::RampParams{}.angle), std::cos(grid::RampParams{}.angle), 0}
              : Vec3{0, 1, 0};
    EXPECT_NEAR(norm(n - expected_n), 0.0, 1e-12);
    if (x < -0.1) {
      // Upstream of the corner nothing has changed yet: the free stream, Mach 2 relative to the grid.
      EXPECT_NEAR(col(row, "cp"), 0.0, 1e-12);
      EXPECT_NEAR(col(row, "mach_relative"), 2.0, 1e-12);
      EXPECT_NEAR(col(row, "pressure"), 1.0 / 1.4, 1e-12);
      ++flat;
    }
  }
  EXPECT_GT(flat, 4);
}

}  // namespace freeflight::coupling
