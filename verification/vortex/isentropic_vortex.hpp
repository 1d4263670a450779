#pragma once
// The isentropic vortex of Yee, Sandham and Djomehri (1999, J. Comput. Phys. 150, eq. 5.1-5.2) in
// freeflight's non-dimensional units, and one run of it convected across a periodic box that translates
// and rotates (verification/vortex).
//
// Yee's vortex (strength beta, core radius 1, gamma) in units where p_inf = rho_inf = T_inf = 1:
//   T = 1 - (gamma - 1) beta^2 / (8 gamma pi^2) exp(1 - r^2),  rho = T^(1/(gamma-1)),  p = rho T,
//   (du, dv) = beta / (2 pi) exp((1 - r^2) / 2) (-y, x).
// freeflight has rho_inf = 1, a_inf = 1, so p_inf = 1/gamma: the same vortex has p scaled by 1/gamma and,
// from the radial balance rho v_theta^2 / r = dp/dr, velocities scaled by 1/sqrt(gamma). The density field
// is unchanged (rho_inf = 1 in both), and the entropy p / rho^gamma is uniform, so the vortex plus any
// uniform stream is an exact, steady-in-its-frame solution of the Euler equations.

#include <cmath>
#include <vector>

#include "core/vec3.hpp"
#include "flow/flow_block.hpp"
#include "flow/gas.hpp"
#include "flow/halo_plan.hpp"
#include "flow/solver.hpp"
#include "flow/time_stepper.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::verification {

struct IsentropicVortex {
  double beta = 5.0;
  double gamma = 1.4;
  Vec3 centre0{};  // vortex axis position (x, y) at t = 0, inertial frame
  Vec3 stream{};   // uniform stream, inertial frame (the vortex is convected with it)

  // Exact primitive state at inertial position x and time t (the axis is parallel to z).
  Vec5 primitive(const Vec3& x, double t) const {
    const double pi = 3.14159265358979323846;
    const double dx = x.x - (centre0.x + stream.x * t);
    const double dy = x.y - (centre0.y + stream.y * t);
    const double r2 = dx * dx + dy * dy;
    const double temp = 1.0 - (gamma - 1.0) * beta * beta / (8.0 * gamma * pi * pi) * std::exp(1.0 - r2);
    const double rho = std::pow(temp, 1.0 / (gamma - 1.0));
    const double swirl = beta / (2.0 * pi * std::sqrt(gamma)) * std::exp(0.5 * (1.0 - r2));
    return {rho, stream.x - swirl * dy, stream.y + swirl * dx, stream.z, rho * temp / gamma};
  }
};

// A square box [-half, half]^2 x [0, depth] of n x n x nk cells, periodic on all six faces, moving with a
// uniform grid speed (pinned: vertices stay, the motion enters the grid fluxes) and rotating about the
// z-axis through the origin (vertices move), advanced with BDF2 over `steps` steps to t_end.
struct VortexRun {
  IsentropicVortex vortex;
  double half = 8.0;
  double stretch = 0.5;
  double depth = 0.5;
  int nk = 2;
  flow::GridMotion motion;
  flow::Numerics numerics;
  double t_end = 1.0;
  int newton = 6;
  int inner = 6;
};

struct VortexError {
  double l2 = 0.0;    // volume-weighted L2 over the cells of rho - rho_exact
  double l1 = 0.0;    // volume-weighted L1
  double linf = 0.0;  // largest |rho - rho_exact|
  double seam = 0.0;  // largest |W_exact - W_inf| over the boundary cells at the end of every step
  double seconds = 0.0;
};

// The n x n x nk grid of the run: [-half, half]^2 x [0, depth], stretched in x and y.
grid::StructuredBlock periodic_stretched_box(const VortexRun& run, int n);

// The run's block at t = 0 on an n x n x nk grid: its motion, the exact vortex at the cell centroids,
// ghost vertices across the periodic seams; with its W / dQ halo plan (one rank) and the free stream.
struct VortexSetUp {
  std::vector<flow::FlowBlock> blocks;
  flow::BlockHalos halos;
  Vec5 w_inf{};
};
VortexSetUp set_up_vortex(const VortexRun& run, int n);

// Runs the case on an n x n x nk grid with `steps` equal steps and returns the density error at t_end
// against the exact vortex at the cell centroids, placed in the inertial frame.
VortexError run_vortex(const VortexRun& run, int n, int steps);

}  // namespace freeflight::verification
