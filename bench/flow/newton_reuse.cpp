// Operator reuse in Newton sub-iterations (flow/operator_reuse.hpp): the isentropic vortex (Yee et al.,
// verification/vortex) convected through a periodic box with BDF2, M Newton sub-iterations a step, the
// implicit operator built at every sub-iteration against once per step (and once every two steps), on a
// fixed box and on a box turning about its axis, slowly and fast (the poses change every step: a reused
// operator has the last build's face normals). Per variant: how far the sub-iterations drive the Newton
// residual,
// ||G(Q^m)|| / ||G(Q^0)|| at each m (geometric mean over the steps after the first two), and the wall time
// of the run, min / median / max over `repeats` rounds run side by side. Not a Google Benchmark.
//   newton_reuse [n] [steps] [newton] [repeats] [threads]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "flow/gas.hpp"
#include "flow/operator_reuse.hpp"
#include "flow/step_phases.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"
#include "grid/metrics.hpp"

namespace freeflight {
namespace {

constexpr double gam = 1.4;
constexpr double half = 8.0;  // the box [-8, 8]^2 x [0, 1]

// Yee's vortex (strength 5, core radius 1) in freeflight's units (p_inf = 1 / gamma), at rest in a
// uniform stream `u` along x (verification/vortex/isentropic_vortex.hpp has the derivation).
Vec5 vortex(const Vec3& x, double u) {
  const double pi = 3.14159265358979323846, beta = 5.0;
  const double r2 = x.x * x.x + x.y * x.y;
  const double temp = 1.0 - (gam - 1.0) * beta * beta / (8.0 * gam * pi * pi) * std::exp(1.0 - r2);
  const double rho = std::pow(temp, 1.0 / (gam - 1.0));
  const double swirl = beta / (2.0 * pi * std::sqrt(gam)) * std::exp(0.5 * (1.0 - r2));
  return {rho, u - swirl * x.y, swirl * x.x, 0.0, rho * temp / gam};
}

struct Outcome {
  std::vector<double> drop;  // per m: the geometric mean of ||G^m|| / ||G^0||
  double seconds = 0.0;
  double cpu_seconds = 0.0;  // the process's CPU time: less sensitive than the wall to a shared machine
  long builds = 0, reuses = 0;
  bool failed = false;
};

Outcome run(int n, int steps, int newton, int rebuild_every, double omega) {
  std::vector<flow::FlowBlock> blocks(1);
  flow::FlowBlock& fb = blocks[0];
  grid::BoxParams bp;
  bp.lo = {-half, -half, 0.0};
  bp.hi = {half, half, 1.0};
  bp.cells = {n, n, 1};
  fb.grid = grid::make_box(bp);
  // Periodic on all six faces: each direction a self-interface shifted by the box's period.
  const std::vector<grid::BlockInterface> periodic = flow::periodic_in_every_direction(0, fb.grid);
  const std::array<int, 3> cells = fb.grid.cells();
  fb.motion.omega = {0.0, 0.0, omega};  // about the z-axis through the origin: the vertices turn
  const double u = 0.5;
  const Vec5 w_inf{1.0, u, 0.0, 0.0, 1.0 / gam};
  flow::initialise_block(fb, w_inf, gam);
  const std::array<int, 3> all_cells[1] = {cells};
  const parallel::BlockDistribution one = parallel::distribute_blocks(std::vector<std::int64_t>{1}, 1, 0);
  flow::BlockHalos vertex_halos(flow::build_halo_plan(flow::HaloKind::vertices, all_cells, periodic, one));
  flow::connect_ghost_vertices(blocks, vertex_halos);
  flow::BlockHalos halos(flow::build_halo_plan(flow::HaloKind::cells, all_cells, periodic, one));
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    flow::put5(fb.q, i, j, k, flow::to_conserved(vortex(fb.metrics.centroid(i, j, k), u), gam));
  });

  flow::Numerics num;
  num.flux.gamma = gam;
  flow::StepControls ctl;
  ctl.dt = 0.5;  // acoustic CFL (|u| + a) dt / h = 1.5 x 0.5 / 0.25 = 3 on the 64^2 box
  ctl.newton = newton;
  ctl.inner = 6;
  ctl.reuse.rebuild_every = rebuild_every;
  flow::OperatorReuse reuse;
  flow::StepState st;
  flow::PhaseTimes times;
  Outcome out;
  std::vector<double> log_drop(std::size_t(newton), 0.0);
  int counted = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (int s = 0; s < steps && !out.failed; ++s) {
    const flow::StepPlan plan = flow::begin_step(blocks, {}, flow::Integrator::bdf2, ctl, st, times);
    flow::StepOutcome o;
    std::vector<double> g(std::size_t(newton), 0.0);
    for (int m = 0; m < newton; ++m) {
      if (!flow::newton_sub_iteration(blocks, halos, num, plan, w_inf, m, o, times, nullptr, &reuse)) {
        out.failed = true;
        break;
      }
      g[std::size_t(m)] = std::sqrt(flow::rhs_norm_squared(fb));  // -G of iterate m, before its update
    }
    flow::end_step(plan, st);
    if (s < 2 || out.failed) continue;  // BDF2's start (c0 = 1, then 3/2) rebuilds in every variant
    for (int m = 0; m < newton; ++m) log_drop[std::size_t(m)] += std::log10(g[std::size_t(m)] / g[0]);
    ++counted;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  for (double l : log_drop) out.drop.push_back(std::pow(10.0, l / std::max(1, counted)));
  out.builds = times.operator_builds;
  out.reuses = times.operator_reuses;
  return out;
}

std::string fmt_drop(double d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1e ", d);
  return b;
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace
}  // namespace freeflight

int main(int argc, char** argv) {
  using namespace freeflight;
  const int n = argc >= 2 ? std::atoi(argv[1]) : 64;
  const int steps = argc >= 3 ? std::atoi(argv[2]) : 40;
  const int newton = argc >= 4 ? std::atoi(argv[3]) : 4;
  const int repeats = argc >= 5 ? std::max(1, std::atoi(argv[4])) : 3;
  omp_set_num_threads(argc >= 6 ? std::atoi(argv[5]) : 1);
  struct Variant {
    const char* name;
    int every;
    double omega;
  };
  const Variant variants[] = {{"fixed, every sub-it", 1, 0.0},
                              {"fixed, once a step", newton, 0.0},
                              {"fixed, every 2 steps", 2 * newton, 0.0},
                              {"turning, every sub-it", 1, 0.05},
                              {"turning, once a step", newton, 0.05},
                              {"turning, every 2 steps", 2 * newton, 0.05},
                              {"spinning, every sub-it", 1, 0.5},
                              {"spinning, once a step", newton, 0.5},
                              {"spinning, every 2 steps", 2 * newton, 0.5}};
  const std::size_t nv = std::size(variants);
  std::printf(
      "vortex %d x %d x 1, BDF2 dt 0.5, %d steps, %d Newton sub-iterations of 6 sweeps; turning: "
      "omega 0.05 (1.4 deg a step), spinning: omega 0.5 (14 deg a step)\n",
      n, n, steps, newton);
  std::printf("load before: %s\n", load_average().c_str());
  std::vector<Outcome> first(nv);
  std::vector<std::vector<double>> wall(nv), cpu(nv);
  for (int r = 0; r < repeats; ++r)
    for (std::size_t v = 0; v < nv; ++v) {
      const Outcome o = run(n, steps, newton, variants[v].every, variants[v].omega);
      if (r == 0) first[v] = o;
      wall[v].push_back(o.seconds);
      cpu[v].push_back(o.cpu_seconds);
    }
  std::printf("load after:  %s\n", load_average().c_str());
  std::printf("  %-24s %7s %7s  %-26s %-22s %s\n", "operator built", "builds", "reuses",
              "||G^m|| / ||G^0||, m = 1..", "wall s min/median/max", "CPU s min/median/max");
  auto three = [](std::vector<double> t) {
    std::sort(t.begin(), t.end());
    char b[64];
    std::snprintf(b, sizeof b, "%.2f / %.2f / %.2f", t.front(), t[t.size() / 2], t.back());
    return std::string(b);
  };
  for (std::size_t v = 0; v < nv; ++v) {
    const Outcome& o = first[v];
    std::string drops;
    for (std::size_t m = 1; m < o.drop.size(); ++m) drops += fmt_drop(o.drop[m]);
    std::printf("  %-24s %7ld %7ld  %-26s %-22s %s%s\n", variants[v].name, o.builds, o.reuses, drops.c_str(),
                three(wall[v]).c_str(), three(cpu[v]).c_str(), o.failed ? "  (failed)" : "");
  }
  return 0;
}
