// Order of accuracy of the moving-grid solver in space and time together: the isentropic vortex of Yee,
// Sandham and Djomehri (1999; beta = 5, core radius 1, gamma = 1.4) convected by a uniform stream across
// a box that translates and rotates, BDF2, dt refined with h, density error at a fixed time against the
// exact convected vortex at the cell centroids in the inertial frame.
//
// The set-up, and why the exact solution is known:
//  - Motion: the box has a uniform grid speed V = (0.1, -0.1, 0.3) (pinned: it enters the grid fluxes
//    only) and rotates at 0.25 rad per unit time about the z-axis through (0.3, -0.2, 0.1), so the
//    vertices turn by 0.5 rad (29 deg) by t = 2. The stream is (0.5, 0.2, 0.15) (Mach 0.56), so the
//    vortex drifts through the grid at |U - V| = 0.5 (plus 0.15 along its axis), from (-0.4, -0.3) to
//    (0.4, 0.3) in grid coordinates, while the grid turns under it.
//  - Periodic on all six faces. The rotation axis is parallel to z, so the k-faces stay planes z = const
//    and the flow (2-D plus a uniform w) is exactly periodic in z; two cells across suffice. In x and y
//    the periodic images lie on a lattice that turns with the box, which is not an exact Euler solution
//    for a general field - but the vortex's perturbation decays like r exp(-r^2 / 2) and the box reaches
//    8 core radii from its centre, so the exact isolated vortex differs from the free stream by less than
//    4e-10 in every cell along the periodic seams throughout the run (measured in every step: `seam`).
//    The images and the seam are thus invisible next to the finest grid's error (~4e-4): the exact
//    solution is the isolated convected vortex. A 10 x 10 box (the usual one) leaves 7e-4 at the seams.
//  - To afford the 16 x 16 box, the grid is stretched smoothly and periodically (spacing 1:3 from centre
//    to faces, same cell sizes on both sides of each seam), so the core sits in the fine part.
//  - Newton: 4 sub-iterations of 4 symmetric Gauss-Seidel sweeps. Against 6 x 6 the errors change by
//    3e-4 relative (n = 96) and halving dt changes them by ~15 % (n = 32): the iteration error is far
//    below the time error, which is itself part of the second-order total.
// The MUSCL limiter is van Albada, as in production; its smooth form tends to the unlimited central
// slope as the grid is refined, so the coarse pair sees a little clipping at the extrema and the observed
// order rises slightly above 2 on the finer pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "isentropic_vortex.hpp"

namespace freeflight::verification {
namespace {

VortexRun study() {
  VortexRun r;
  r.vortex.stream = {0.5, 0.2, 0.15};
  r.motion.velocity = {0.1, -0.1, 0.3};
  r.motion.omega = {0.0, 0.0, 0.25};
  r.motion.point = {0.3, -0.2, 0.1};
  r.t_end = 2.0;
  // Centred drift in grid coordinates: -(U - V) t_end / 2 at t = 0 (the axial part is irrelevant).
  r.vortex.centre0 = {-0.5 * r.t_end * (r.vortex.stream.x - r.motion.velocity.x),
                      -0.5 * r.t_end * (r.vortex.stream.y - r.motion.velocity.y), 0.0};
  r.newton = 4;
  r.inner = 4;
  return r;
}

// Runs the grids (steps = n / 4: dt equals the finest spacing 8 / n, an acoustic CFL of ~2 there, on every
// grid) and checks the observed L2 order of each consecutive pair. Also writes the table to
// report_vortex_<tag>.md in the working directory (the test's build folder), which scripts/verify-report
// gathers.
void expect_order(const std::string& tag, const VortexRun& run, std::vector<int> grids, double steps_per_cell,
                  double min_order) {
  std::ofstream md("report_vortex_" + tag + ".md");
  md << "## Isentropic vortex, translating and rotating periodic box (" << tag << ")\n\n"
     << "| cells | steps | L2 | L1 | Linf | order L2 | order L1 |\n|---|---|---|---|---|---|---|\n";
  std::vector<VortexError> errs;
  for (int n : grids) {
    const int steps = int(std::lround(steps_per_cell * n));
    errs.push_back(run_vortex(run, n, steps));
    const VortexError& e = errs.back();
    std::printf(
        "vortex: %3d x %3d x %d cells, %3d steps: density error L2 %.4e  L1 %.4e  Linf %.4e  "
        "(seam %.1e, %.1f s)\n",
        n, n, run.nk, steps, e.l2, e.l1, e.linf, e.seam, e.seconds);
    // The seam must stay free stream to far below the discretisation error (see the file comment).
    EXPECT_LT(e.seam, 1e-9);
    ASSERT_TRUE(std::isfinite(e.l2));
  }
  for (std::size_t g = 1; g < grids.size(); ++g) {
    const double ratio = double(grids[g]) / grids[g - 1];
    const double p2 = std::log(errs[g - 1].l2 / errs[g].l2) / std::log(ratio);
    const double p1 = std::log(errs[g - 1].l1 / errs[g].l1) / std::log(ratio);
    const double pinf = std::log(errs[g - 1].linf / errs[g].linf) / std::log(ratio);
    std::printf("vortex: observed order %d -> %d: L2 %.3f  L1 %.3f  Linf %.3f\n", grids[g - 1], grids[g], p2,
                p1, pinf);
    EXPECT_GE(p2, min_order) << grids[g - 1] << " -> " << grids[g];
  }
  for (std::size_t g = 0; g < grids.size(); ++g) {
    md << "| " << grids[g] << "x" << grids[g] << "x" << run.nk << " | "
       << std::lround(steps_per_cell * grids[g]) << " | " << errs[g].l2 << " | " << errs[g].l1 << " | "
       << errs[g].linf << " | ";
    if (g == 0) {
      md << "| |\n";
      continue;
    }
    const double ratio = double(grids[g]) / grids[g - 1];
    md << std::log(errs[g - 1].l2 / errs[g].l2) / std::log(ratio) << " | "
       << std::log(errs[g - 1].l1 / errs[g].l1) / std::log(ratio) << " |\n";
  }
}

// The issue asks for at least 1.8 (second order in space and time; the margin below 2 allows the
// limiter's clipping of the extrema on the coarsest grid). Measured: 2.10 and 2.43.
TEST(VortexOrder, RoeThreeGrids) { expect_order("roe", study(), {24, 48, 96}, 0.25, 1.8); }

// The same study one level finer (slow: 36 s on one idle core, ~4 min on a busy 2-core machine).
TEST(VortexOrder, RoeFinerGrids) { expect_order("roe_fine", study(), {48, 96, 192}, 0.25, 1.8); }

// Steger-Warming residual: its first-order A+- operator is not the derivative of the split flux, and at
// the Roe study's CFL ~2 the Newton iteration diverges, so half the time step and 6 sub-iterations.
TEST(VortexOrder, StegerWarmingThreeGrids) {
  VortexRun run = study();
  run.numerics.scheme = flow::Scheme::steger_warming;
  run.newton = 6;
  expect_order("steger_warming", run, {24, 48, 96}, 0.5, 1.8);
}

}  // namespace
}  // namespace freeflight::verification
