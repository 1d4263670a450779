// Surface loads against exact answers (issue 8 "Verification"), from converged flow runs
// (coupling::run_flow's final blocks) with the wall regions tagged by body here:
//  - the supersonic ramp (Mach 2, 15 deg): the wall force on the ramp face beyond a corner distance equals
//    the exact oblique-shock pressure rise (p2 - p1) times that wetted area, and the whole-ramp force's
//    corner error shrinks with the grid; moments about two points differ by the lever of the force to
//    round-off;
//  - the supersonic wedge (the ramp generator with no upstream length: the shock sits on the tip): the
//    whole wedge face's force equals (p2 - p1) times its area, converging;
//  - d'Alembert: inviscid Mach 0.3 past the circular cylinder: the drag coefficient tends to zero with
//    refinement, its observed order reported.
// CI (label verification) runs the coarse grids, make verify (label slow) adds the fine ones.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coupling/body_loads.hpp"
#include "coupling/flow_run.hpp"
#include "flow/gas.hpp"
#include "flow/solver.hpp"
#include "shock_measure.hpp"

namespace freeflight::verification {
namespace {

namespace fs = std::filesystem;
using coupling::BlockSource;
using coupling::FlowBlockConfig;
using coupling::FlowConfig;
using flow::BcKind;
using grid::Side;

constexpr double gam = 1.4;

coupling::FlowResult run(const FlowConfig& cfg, const std::string& name) {
  coupling::RunContext ctx;
  ctx.output_dir = fs::temp_directory_path() / ("ff_verify_loads_" + name);
  fs::remove_all(ctx.output_dir);
  fs::create_directories(ctx.output_dir);
  ctx.quiet = true;
  return coupling::run_flow(cfg, ctx);
}

FlowConfig quiet_case(double mach) {
  FlowConfig cfg;
  cfg.freestream.mach = mach;
  cfg.freestream.gamma = gam;
  cfg.output.vtk = false;
  cfg.output.plot3d = false;
  cfg.output.checkpoint_minutes = 0.0;
  return cfg;
}

// The loads of `bodies` bodies on the run's final state: primitives and wall ghosts refreshed from Q (the
// run ends on an update), then reduced as a run would (one rank here).
std::vector<flow::WallLoads> final_loads(coupling::FlowResult& r, const FlowConfig& cfg, std::size_t bodies,
                                         std::span<const Vec3> points,
                                         flow::WallPressure pressure = flow::WallPressure::face_state) {
  const Vec5 w_inf = coupling::freestream_state(cfg.freestream);
  coupling::FlowBlockSet set;
  set.distribution = r.distribution;
  for (flow::FlowBlock& fb : r.blocks) {
    flow::compute_primitives(fb, gam);
    flow::apply_boundaries(fb, w_inf, gam);
    if (pressure == flow::WallPressure::wall_flux) {  // the face fluxes of this state
      flow::Numerics num = cfg.numerics;
      num.flux.gamma = gam;
      flow::compute_residual(fb, num);
    }
    set.local.push_back(fb);
  }
  return coupling::reduce_body_loads(set, bodies, 1.0 / gam, points, pressure);
}

ObliqueShock exact_shock() { return oblique_shock_weak(2.0, 15.0, gam); }

// ---------------------------------------------------------------------------------------------- ramp

struct RampLoads {
  int ni = 0;
  double window_error = 0.0;       // |F_window - F_exact| / |F_exact| beyond the corner distance
  double window_error_flux = 0.0;  // the same with the wall flux's pressure (WallPressure::wall_flux)
  double whole_error = 0.0;        // the same over the whole ramp face
  double transfer = 0.0;           // |M_b - (M_a + (a - b) x F)| / (|F| |a - b|)
  double drop = 1.0;
  long steps = 0;
};

// Mach 2 over the 15 deg ramp (verification/ramp/common.toml's numerics), or the wedge when
// `upstream` is 0. The wall is cut into body 0 (ahead of the corner), body 1 (the ramp face within
// `corner_distance` of the corner, along x) and body 2 (the rest of the ramp face).
RampLoads ramp_loads(std::array<int, 3> cells, double upstream, double corner_distance,
                     const std::string& name) {
  FlowConfig cfg = quiet_case(2.0);
  FlowBlockConfig bc;
  bc.source = BlockSource::ramp;
  bc.ramp.cells = cells;
  bc.ramp.upstream_length = upstream;
  bc.ramp.ramp_length = 1.5;
  bc.ramp.height = 1.0;
  bc.ramp.span = 0.1;
  const grid::StructuredBlock g = grid::make_ramp(bc.ramp);
  int i_corner = 0, i_window = 0;  // first cells at and beyond the corner distance
  while (g.vertex(i_corner, 0, 0).x < -1e-12) ++i_corner;
  i_window = i_corner;
  while (g.vertex(i_window, 0, 0).x < corner_distance - 1e-12) ++i_window;
  const IndexBox all{{0, 0, 0}, cells};
  bc.boundaries = {{BcKind::supersonic_inflow, Side::imin, all},
                   {BcKind::extrapolation, Side::imax, all},
                   {BcKind::extrapolation, Side::jmax, all},
                   {BcKind::symmetry, Side::kmin, all},
                   {BcKind::symmetry, Side::kmax, all}};
  const auto wall = [&](int lo, int hi, int body) {
    if (hi > lo)
      bc.boundaries.push_back(
          {BcKind::tangent_wall, Side::jmin, {{lo, 0, 0}, {hi, cells[1], cells[2]}}, body});
  };
  wall(0, i_corner, 0);
  wall(i_corner, i_window, 1);
  wall(i_window, cells[0], 2);
  cfg.blocks = {bc};
  cfg.numerics.limiter = flow::Limiter::van_albada;
  cfg.time.controls.cfl = 10.0;
  cfg.time.controls.inner = 4;
  cfg.time.cfl_control.enabled = false;
  cfg.time.schedule = {{20, {}, 40.0, {}, {}, {}, {}, {}}, {60, {}, 200.0, {}, {}, {}, {}, {}}};
  cfg.time.steps = 2000;
  cfg.time.residual_orders = 9.0;
  coupling::FlowResult r = run(cfg, name);

  const ObliqueShock ex = exact_shock();
  const double p1 = 1.0 / gam, dp = (ex.p2_p1 - 1.0) * p1;
  const double th = 15.0 * M_PI / 180.0;
  const Vec3 n_into_fluid{-std::sin(th), std::cos(th), 0.0};
  const auto exact_force = [&](double x_from) {  // on the ramp face from x_from to its end
    const double area = (1.5 - x_from) / std::cos(th) * 0.1;
    return -dp * area * n_into_fluid;
  };
  const Vec3 a{0.0, 0.0, 0.05}, b{1.0, -2.0, 0.3};
  const Vec3 pa[3] = {a, a, a}, pb[3] = {b, b, b};
  const std::vector<flow::WallLoads> la = final_loads(r, cfg, 3, pa);
  const std::vector<flow::WallLoads> lb = final_loads(r, cfg, 3, pb);
  const std::vector<flow::WallLoads> lf = final_loads(r, cfg, 3, pa, flow::WallPressure::wall_flux);
  RampLoads out;
  out.ni = cells[0];
  out.drop = r.residual_drop;
  out.steps = r.steps;
  const Vec3 window_exact = exact_force(g.vertex(i_window, 0, 0).x);
  out.window_error = norm(la[2].force - window_exact) / norm(window_exact);
  out.window_error_flux = norm(lf[2].force - window_exact) / norm(window_exact);
  // The whole wall against the exact force on the ramp face (the flat wall ahead of the corner feels p1
  // exactly, no load against the free stream's pressure): the corner region's error.
  const Vec3 whole = la[0].force + la[1].force + la[2].force, whole_exact = exact_force(0.0);
  out.whole_error = norm(whole - whole_exact) / norm(whole_exact);
  for (std::size_t k = 0; k < 3; ++k) {
    if (norm(la[k].force) == 0.0) continue;
    const Vec3 expected = la[k].moment + cross(a - b, la[k].force);
    out.transfer = std::max(out.transfer, norm(lb[k].moment - expected) / (norm(la[k].force) * norm(a - b)));
  }
  fmt::print(
      "{} {} x {}: {} steps, residual {:.1e}; F beyond x = {:.3f}: ({:.6f}, {:.6f}) exact ({:.6f}, {:.6f}), "
      "error {:.3e} (wall flux {:.3e}); whole face error {:.3e}; moment transfer {:.1e}\n",
      upstream > 0.0 ? "ramp" : "wedge", cells[0], cells[1], out.steps, out.drop, g.vertex(i_window, 0, 0).x,
      la[2].force.x, la[2].force.y, window_exact.x, window_exact.y, out.window_error, out.window_error_flux,
      out.whole_error, out.transfer);
  return out;
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

// Coarse (49 x 12) and medium (99 x 25) ramps: the force beyond 0.3 of the corner to 1 % (measured
// 0.23 % and 0.13 %), the whole face's error falling (4.4 %, 2.1 %), the moment transfer to round-off.
TEST(RampLoads, WallForceIsTheObliqueShockPressureTimesTheArea) {
  const RampLoads c = ramp_loads({49, 12, 1}, 0.5, 0.3, "ramp_c");
  const RampLoads m = ramp_loads({99, 25, 1}, 0.5, 0.3, "ramp_m");
  fmt::print("ramp: window error {:.3e} -> {:.3e}, whole face {:.3e} -> {:.3e} (order {:.2f})\n",
             c.window_error, m.window_error, c.whole_error, m.whole_error,
             order(c.whole_error, m.whole_error));
  for (const RampLoads& r : {c, m}) {
    EXPECT_LE(r.drop, 1e-8);
    EXPECT_LE(r.transfer, 1e-14);
  }
  EXPECT_LE(m.window_error, 0.01);
  EXPECT_LE(m.window_error_flux, 0.01);  // the runs' loads histories take the wall flux's pressure
  EXPECT_LT(m.whole_error, c.whole_error);
}

TEST(WedgeLoads, WallForceIsTheObliqueShockPressureTimesTheArea) {
  const RampLoads c = ramp_loads({36, 12, 1}, 0.0, 0.3, "wedge_c");
  const RampLoads m = ramp_loads({72, 24, 1}, 0.0, 0.3, "wedge_m");
  fmt::print("wedge: window error {:.3e} -> {:.3e}, whole face {:.3e} -> {:.3e} (order {:.2f})\n",
             c.window_error, m.window_error, c.whole_error, m.whole_error,
             order(c.whole_error, m.whole_error));
  EXPECT_LE(m.window_error, 0.01);
  EXPECT_LE(m.window_error_flux, 0.01);
  EXPECT_LE(m.whole_error, 0.03);
  EXPECT_LT(m.whole_error, c.whole_error);
  EXPECT_LE(m.transfer, 1e-14);
}

// Measured: window 1.31e-3, 3.50e-4, 1.69e-4; whole face 2.10e-2, 1.05e-2, 5.29e-3 (orders 0.99, 0.99).
TEST(RampLoadsFine, ConvergesOnThreeGrids) {
  const RampLoads c = ramp_loads({99, 25, 1}, 0.5, 0.3, "ramp_fc");
  const RampLoads m = ramp_loads({199, 50, 1}, 0.5, 0.3, "ramp_fm");
  const RampLoads f = ramp_loads({399, 100, 1}, 0.5, 0.3, "ramp_ff");
  fmt::print(
      "ramp, three grids: whole-face error {:.3e} {:.3e} {:.3e}, orders {:.2f} {:.2f}; window {:.3e} "
      "{:.3e} {:.3e}\n",
      c.whole_error, m.whole_error, f.whole_error, order(c.whole_error, m.whole_error),
      order(m.whole_error, f.whole_error), c.window_error, m.window_error, f.window_error);
  EXPECT_LT(f.whole_error, m.whole_error);
  EXPECT_LE(f.window_error, 0.002);
}

// Measured: window 1.28e-3, 3.59e-4, 1.65e-4; whole face 2.20e-2, 1.11e-2, 5.55e-3 (orders 0.99, 0.99).
TEST(WedgeLoadsFine, ConvergesOnThreeGrids) {
  const RampLoads c = ramp_loads({72, 24, 1}, 0.0, 0.3, "wedge_fc");
  const RampLoads m = ramp_loads({144, 48, 1}, 0.0, 0.3, "wedge_fm");
  const RampLoads f = ramp_loads({288, 96, 1}, 0.0, 0.3, "wedge_ff");
  fmt::print("wedge, three grids: whole-face error {:.3e} {:.3e} {:.3e}, orders {:.2f} {:.2f}\n",
             c.whole_error, m.whole_error, f.whole_error, order(c.whole_error, m.whole_error),
             order(m.whole_error, f.whole_error));
  EXPECT_LT(f.whole_error, m.whole_error);
}

// ------------------------------------------------------------------------------------------ cylinder

struct CylinderDrag {
  double cd = 0.0, cl = 0.0;  // with the wall state's pressure (WallPressure::face_state)
  double cd_flux = 0.0;       // with the wall flux's (WallPressure::wall_flux)
  double drop = 1.0;
  long steps = 0;
};

// Mach 0.3 past the cylinder of radius 0.5 on the four-block O-grid out to 20 radii
// (verification/multiblock/cylinder_sphere.cpp's case), every block's wall in body 0.
CylinderDrag cylinder_drag(std::array<int, 3> cells, const std::string& name) {
  FlowConfig cfg = quiet_case(0.3);
  const int blocks = 4;
  for (int b = 0; b < blocks; ++b) {
    FlowBlockConfig bc;
    bc.source = BlockSource::cylinder_ogrid;
    bc.cylinder.cells = cells;
    bc.cylinder.blocks = blocks;
    bc.cylinder.block = b;
    bc.cylinder.radius = 0.5;
    bc.cylinder.outer_radius = 20.0;
    bc.cylinder.wall_spacing = 0.16 / double(cells[0]);
    bc.cylinder.span = 0.1;
    bc.cylinder.name = "cylinder" + std::to_string(b + 1);
    bc.cylinder.index = b;
    const IndexBox all{{0, 0, 0}, {cells[0] / blocks, cells[1], cells[2]}};
    bc.boundaries = {{BcKind::tangent_wall, Side::jmin, all, 0},
                     {BcKind::farfield, Side::jmax, all},
                     {BcKind::symmetry, Side::kmin, all},
                     {BcKind::symmetry, Side::kmax, all}};
    cfg.blocks.push_back(bc);
  }
  cfg.numerics.limiter = flow::Limiter::van_albada;
  cfg.time.controls.cfl = 5.0;
  cfg.time.cfl_control.enabled = false;
  cfg.time.controls.inner = 6;
  cfg.time.steps = 2500;
  cfg.time.residual_orders = 9.0;
  coupling::FlowResult r = run(cfg, name);
  const Vec3 pts[1] = {{0.0, 0.0, 0.0}};
  const std::vector<flow::WallLoads> l = final_loads(r, cfg, 1, pts);
  const std::vector<flow::WallLoads> lf = final_loads(r, cfg, 1, pts, flow::WallPressure::wall_flux);
  const double q = 0.5 * 0.3 * 0.3, area = 1.0 * 0.1;  // diameter x span
  CylinderDrag out;
  out.cd = l[0].force.x / (q * area);
  out.cl = l[0].force.y / (q * area);
  out.cd_flux = lf[0].force.x / (q * area);
  out.drop = r.residual_drop;
  out.steps = r.steps;
  fmt::print(
      "cylinder {} x {}: {} steps, residual {:.1e}: C_D {:.4e} (wall flux), {:.4e} (wall state), C_L "
      "{:.1e}\n",
      cells[0], cells[1], out.steps, out.drop, out.cd_flux, out.cd, out.cl);
  return out;
}

// The drag the discrete momentum balance feels (the wall flux's pressure) is the scheme's dissipation and
// falls at second order (measured 0.441, 0.112, 0.0224 on 32 x 16, 64 x 32, 128 x 64: orders 1.98 and
// 2.32). The wall state's pressure, the wall cell's own, is first order at a curved wall (it misses the
// normal pressure gradient of the turning flow), and its drag is a small difference of the two halves'
// large forces (C_x of either half about 0.3): 0.204, -0.0077, -0.0195, no order, bounded by 0.03 once
// the grid resolves the flow.
TEST(DAlembert, CylinderDragFallsWithRefinement) {
  const CylinderDrag c = cylinder_drag({32, 16, 1}, "cyl_c");
  const CylinderDrag m = cylinder_drag({64, 32, 1}, "cyl_m");
  fmt::print(
      "cylinder drag (wall flux) {:.4e} -> {:.4e}: observed order {:.2f}; wall state {:.4e} -> {:.4e}\n",
      c.cd_flux, m.cd_flux, order(c.cd_flux, m.cd_flux), c.cd, m.cd);
  EXPECT_GT(m.cd_flux, 0.0);  // dissipation drags; it never pushes
  EXPECT_GE(order(c.cd_flux, m.cd_flux), 1.8);
  EXPECT_LE(std::abs(m.cd), 0.03);
  EXPECT_LE(std::abs(m.cl), 1e-6);  // the grid and the flow are symmetric about y = 0
}

TEST(DAlembertFine, CylinderDragOrderOnThreeGrids) {
  const CylinderDrag c = cylinder_drag({32, 16, 1}, "cyl_fc");
  const CylinderDrag m = cylinder_drag({64, 32, 1}, "cyl_fm");
  const CylinderDrag f = cylinder_drag({128, 64, 1}, "cyl_ff");
  const double p1 = order(c.cd_flux, m.cd_flux), p2 = order(m.cd_flux, f.cd_flux);
  fmt::print(
      "cylinder drag (wall flux) {:.4e} {:.4e} {:.4e}: observed orders {:.2f} {:.2f}; wall state {:.4e} "
      "{:.4e} {:.4e}\n",
      c.cd_flux, m.cd_flux, f.cd_flux, p1, p2, c.cd, m.cd, f.cd);
  EXPECT_GE(p2, 1.8);
  EXPECT_LE(std::abs(f.cd), 0.03);
}

}  // namespace
}  // namespace freeflight::verification
