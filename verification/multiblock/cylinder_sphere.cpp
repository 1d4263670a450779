// Curved multi-block grids (issue 13, verification):
//  - a free stream stays uniform to 1e-12 on the cylinder's four-block O-grid and on its one-block O-grid
//    with a seam (far field inside and out, so the uniform stream is the exact solution), and on a sphere's
//    grid with two polar axes and an azimuthal seam;
//  - Mach 0.3 past the cylinder (inviscid): the surface pressure is symmetric top-bottom to the
//    convergence level (the grid and the flow are symmetric about y = 0) and fore-aft to discretisation
//    error (the exact flow is; the scheme's dissipation is not), and on three grids the entropy error falls
//    at an observed order >= 1.8 (slow: make verify).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>

#include "coupling/flow_run.hpp"
#include "flow/gas.hpp"

namespace freeflight {
namespace {

namespace fs = std::filesystem;
using coupling::BlockSource;
using coupling::FlowBlockConfig;
using coupling::FlowConfig;
using flow::BcKind;
using grid::Side;

coupling::FlowResult run(const FlowConfig& cfg, const std::string& name) {
  coupling::RunContext ctx;
  ctx.output_dir = fs::temp_directory_path() / ("ff_verify_curved_" + name);
  fs::remove_all(ctx.output_dir);
  fs::create_directories(ctx.output_dir);
  ctx.quiet = true;
  return coupling::run_flow(cfg, ctx);
}

FlowConfig quiet_case(double mach) {
  FlowConfig cfg;
  cfg.freestream.mach = mach;
  cfg.output.vtk = false;
  cfg.output.plot3d = false;
  cfg.output.checkpoint_minutes = 0.0;
  return cfg;
}

// The cylinder O-grid as `blocks` blocks around; jmin is the wall (or a far field), jmax the far field.
FlowConfig cylinder(int blocks, std::array<int, 3> cells, BcKind inner, double mach,
                    double outer_radius = 10.0, double wall_spacing = 0.0) {
  FlowConfig cfg = quiet_case(mach);
  for (int b = 0; b < blocks; ++b) {
    FlowBlockConfig bc;
    bc.source = BlockSource::cylinder_ogrid;
    bc.cylinder.cells = cells;
    bc.cylinder.blocks = blocks;
    bc.cylinder.block = b;
    bc.cylinder.radius = 0.5;
    bc.cylinder.outer_radius = outer_radius;
    bc.cylinder.wall_spacing = wall_spacing;
    bc.cylinder.span = 0.1;
    bc.cylinder.name = "cylinder" + std::to_string(b + 1);
    bc.cylinder.index = b;
    const IndexBox all{{0, 0, 0}, {cells[0] / blocks, cells[1], cells[2]}};
    bc.boundaries = {{inner, Side::jmin, all},
                     {BcKind::farfield, Side::jmax, all},
                     {BcKind::symmetry, Side::kmin, all},
                     {BcKind::symmetry, Side::kmax, all}};
    cfg.blocks.push_back(bc);
  }
  return cfg;
}

// Largest deviation of any conserved variable from the free stream, relative to its scale.
double deviation(const coupling::FlowResult& r, const FlowConfig& cfg) {
  const double gamma = cfg.freestream.gamma;
  const Vec5 q_inf = flow::to_conserved(coupling::freestream_state(cfg.freestream), gamma);
  const double scale[5] = {1.0, 1.0, 1.0, 1.0, q_inf[4]};
  double worst = 0.0;
  for (const flow::FlowBlock& fb : r.blocks) {
    const auto n = fb.cells();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          for (int c = 0; c < 5; ++c)
            worst = std::max(worst, std::abs(fb.q(i, j, k, c) - q_inf[c]) / scale[c]);
  }
  return worst;
}

void unsteady(FlowConfig& cfg, int steps) {
  cfg.time.integrator = flow::Integrator::bdf2;
  cfg.time.controls.dt = 0.5;
  cfg.time.controls.newton = 2;
  cfg.time.controls.inner = 4;
  cfg.time.steps = steps;
}

TEST(CurvedFreeStream, CylinderFourBlocks) {
  FlowConfig cfg = cylinder(4, {48, 16, 1}, BcKind::farfield, 0.3);
  cfg.freestream.alpha = 0.35;
  unsteady(cfg, 10);
  EXPECT_LE(deviation(run(cfg, "cyl4"), cfg), 1e-12);
}

TEST(CurvedFreeStream, CylinderOneBlockWithASeam) {
  FlowConfig cfg = cylinder(1, {48, 16, 1}, BcKind::farfield, 0.3);
  cfg.freestream.alpha = 0.35;
  unsteady(cfg, 10);
  EXPECT_LE(deviation(run(cfg, "cyl1"), cfg), 1e-12);
}

TEST(CurvedFreeStream, SphereWithTwoPolarAxes) {
  FlowConfig cfg = quiet_case(0.5);
  cfg.freestream.alpha = 0.2;
  cfg.freestream.beta = 0.1;
  FlowBlockConfig bc;
  bc.source = BlockSource::sphere;
  bc.sphere.cells = {6, 12, 16};
  const IndexBox all{{0, 0, 0}, bc.sphere.cells};
  bc.boundaries = {{BcKind::farfield, Side::imin, all},
                   {BcKind::farfield, Side::imax, all},
                   {BcKind::polar_axis, Side::jmin, all},
                   {BcKind::polar_axis, Side::jmax, all}};
  cfg.blocks = {bc};
  unsteady(cfg, 10);
  EXPECT_LE(deviation(run(cfg, "sphere"), cfg), 1e-12);
}

struct WallPressure {
  std::map<long, double> cp;  // by the wall cell's angle in 1e-9 rad, -pi < theta <= pi
};

// Steady Mach 0.3 past the cylinder; the wall cells' pressure coefficients by angle, and the entropy error
// (p / rho^gamma against the free stream's, minus 1) in the volume-weighted L2 norm over every cell.
struct CylinderFlow {
  WallPressure wall;
  double entropy_l2 = 0.0;
  long steps = 0;
  double drop = 1.0;
};

CylinderFlow cylinder_flow(std::array<int, 3> cells, const std::string& name, double orders = 10.0) {
  // Out to 20 radii, the first radial cell about square at the wall (as examples/cylinder): a spacing
  // that scales with the circumferential cells keeps the three grids of the order test alike.
  FlowConfig cfg = cylinder(4, cells, BcKind::tangent_wall, 0.3, 20.0, 0.16 / double(cells[0]));
  cfg.time.integrator = flow::Integrator::steady;
  // van Albada (smooth: minmod clips the smooth extrema and gave observed orders 1.24 and 1.47 here) at a
  // fixed CFL 5: at CFL 10 its residual stalls near 4e-2, and the automatic CFL growth to 1000 makes the
  // low-Mach start overshoot (measured on the 64 x 32 grid).
  cfg.numerics.limiter = flow::Limiter::van_albada;
  cfg.time.controls.cfl = 5.0;
  cfg.time.cfl_control.enabled = false;
  cfg.time.controls.inner = 6;
  cfg.time.steps = 2500;
  cfg.time.residual_orders = orders;
  const coupling::FlowResult r = run(cfg, name);
  const double gamma = cfg.freestream.gamma, m = cfg.freestream.mach;
  const Vec5 w_inf = coupling::freestream_state(cfg.freestream);
  const double s_inf = w_inf[4] / std::pow(w_inf[0], gamma);
  CylinderFlow out;
  out.steps = r.steps;
  out.drop = r.residual_drop;
  double sum = 0.0, vol = 0.0;
  for (const flow::FlowBlock& fb : r.blocks) {
    const auto n = fb.cells();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const Vec5 w = flow::to_primitive(flow::get5(fb.q, i, j, k), gamma);
          const double e = w[4] / std::pow(w[0], gamma) / s_inf - 1.0;
          const double v = fb.metrics.volume(i, j, k);
          sum += e * e * v;
          vol += v;
          if (j == 0 && k == 0) {
            const Vec3 c = fb.metrics.centroid(i, j, k);
            const double cp = (w[4] - w_inf[4]) / (0.5 * w_inf[0] * m * m);
            out.wall.cp[std::lround(std::atan2(c.y, c.x) * 1e9)] = cp;
          }
        }
  }
  out.entropy_l2 = std::sqrt(sum / vol);
  return out;
}

// The largest difference of cp between mirror angles: theta <-> -theta (top-bottom) or pi - theta
// (fore-aft).
double asymmetry(const WallPressure& w, bool fore_aft) {
  double worst = 0.0;
  for (const auto& [key, cp] : w.cp) {
    const double t = double(key) * 1e-9;
    double m = fore_aft ? M_PI - t : -t;
    if (m > M_PI) m -= 2.0 * M_PI;
    // The mirror cell's angle, to 1e-6 rad (atan2 of the mirrored centroid rounds on its own).
    const auto it = w.cp.lower_bound(std::lround(m * 1e9) - 1000);
    if (it == w.cp.end() || it->first > std::lround(m * 1e9) + 1000) {
      ADD_FAILURE() << "no wall cell at the mirror angle of " << t;
      return INFINITY;
    }
    worst = std::max(worst, std::abs(cp - it->second));
  }
  return worst;
}

TEST(CylinderFlow, SurfacePressureSymmetric) {
  // Top-bottom the cp differ by what the iteration has left: on the two-dimensional path (flow/planar.hpp)
  // 1.2e-7, 1.2e-8, 1.2e-9 at 10, 11, 12 orders (measured; the three-dimensional path had 1.2e-9 at 10
  // orders in 1,077 steps, the two-dimensional one takes 940 steps to 11).
  const CylinderFlow f = cylinder_flow({64, 32, 1}, "cyl_flow", 11.0);
  ASSERT_LE(f.drop, 1e-11) << f.steps << " steps";
  EXPECT_LE(asymmetry(f.wall, false), 1e-7);
  const double fa = asymmetry(f.wall, true);
  std::printf("cylinder 64 x 32: %ld steps, fore-aft asymmetry of cp %.3e, entropy error %.3e\n", f.steps, fa,
              f.entropy_l2);
  // Fore-aft the numerical dissipation lowers the rear stagnation pressure (0.53 of cp below the front's
  // on this grid, measured): a discretisation error, which the order test below shows falling with
  // refinement (0.80, 0.53, 0.29 on 32 x 16, 64 x 32, 128 x 64). The bound catches what a broken wall or
  // interface does to it.
  EXPECT_LE(fa, 0.8);
  // The front stagnation point (theta = pi): the isentropic cp = ((1 + M^2/5)^3.5 - 1) / (0.7 M^2) = 1.0227;
  // the wall cell's centroid lies half a cell off the stagnation line (measured 0.995).
  const auto front = f.wall.cp.lower_bound(std::lround((M_PI - 0.1) * 1e9));
  double best = -1e9;
  for (auto it = front; it != f.wall.cp.end(); ++it) best = std::max(best, it->second);
  auto back = f.wall.cp.begin();
  for (; back != f.wall.cp.end() && back->first < std::lround((-M_PI + 0.1) * 1e9); ++back)
    best = std::max(best, back->second);
  EXPECT_NEAR(best, 1.0227, 0.05);
}

TEST(CylinderFlow, EntropyErrorConvergesAtSecondOrder) {
  const CylinderFlow a = cylinder_flow({32, 16, 1}, "cyl_a");
  const CylinderFlow b = cylinder_flow({64, 32, 1}, "cyl_b");
  const CylinderFlow c = cylinder_flow({128, 64, 1}, "cyl_c");
  const double p1 = std::log2(a.entropy_l2 / b.entropy_l2), p2 = std::log2(b.entropy_l2 / c.entropy_l2);
  std::printf(
      "entropy error %.3e %.3e %.3e: observed orders %.2f %.2f; fore-aft cp asymmetry %.3e %.3e %.3e\n",
      a.entropy_l2, b.entropy_l2, c.entropy_l2, p1, p2, asymmetry(a.wall, true), asymmetry(b.wall, true),
      asymmetry(c.wall, true));
  EXPECT_GE(p2, 1.8);
  EXPECT_LT(asymmetry(c.wall, true), asymmetry(a.wall, true));
}

}  // namespace
}  // namespace freeflight
