// Steps a steady ramp (Mach 2 over 15 deg, the examples/ramp set-up: CFL 10, 40 from step 20, 200 from
// step 60, 4 sweeps per step) needs to drop its residual by N orders, with each Gauss-Seidel ordering:
// the convergence side of the smoother comparison (README "Threads"). Not a Google Benchmark: it
// counts steps; the wall time it prints is one run's.
//   ramp_steps [ni nj nk] [orders] [threads]
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "flow/gas.hpp"
#include "flow/time_stepper.hpp"
#include "grid/generators.hpp"

namespace freeflight {
namespace {

constexpr double gam = 1.4;

double total(const std::array<double, 5>& a) {
  double s = 0.0;
  for (double v : a) s += v * v;
  return std::sqrt(s);
}

struct Outcome {
  long steps = 0;
  double orders = 0.0;
  double seconds = 0.0;
};

Outcome run(std::array<int, 3> cells, double orders, flow::Smoother smoother) {
  grid::RampParams rp;
  rp.cells = cells;
  std::vector<flow::FlowBlock> blocks(1);
  flow::FlowBlock& fb = blocks[0];
  fb.grid = grid::make_ramp(rp);
  const IndexBox box = fb.grid.cell_box();
  using flow::BcKind;
  using flow::Side;
  fb.boundaries = {{BcKind::supersonic_inflow, Side::imin, box}, {BcKind::extrapolation, Side::imax, box},
                   {BcKind::tangent_wall, Side::jmin, box},      {BcKind::extrapolation, Side::jmax, box},
                   {BcKind::symmetry, Side::kmin, box},          {BcKind::symmetry, Side::kmax, box}};
  const Vec5 w_inf = flow::freestream_primitive(2.0, 0.0, 0.0, gam);
  flow::initialise_block(fb, w_inf, gam);
  flow::Numerics num;
  num.flux.gamma = gam;
  num.smoother = smoother;
  flow::StepControls base;
  base.cfl = 10.0;
  base.inner = 4;
  const std::vector<flow::ScheduleEntry> schedule = {{20, {}, 40.0, {}, {}, {}}, {60, {}, 200.0, {}, {}, {}}};
  flow::StepState state;
  flow::PhaseTimes times;
  flow::BlockHalos halos;  // one block, no interfaces
  const auto t0 = std::chrono::steady_clock::now();
  double first = 0.0;
  Outcome out;
  for (long step = 1; step <= 5000; ++step) {
    const flow::StepOutcome o =
        flow::advance_step(blocks, halos, num, flow::Integrator::steady,
                           flow::controls_at(base, schedule, step), w_inf, state, times);
    if (o.failed) {
      std::printf("  %s failed at step %ld\n", std::string(name_of(smoother)).c_str(), step);
      break;
    }
    if (step == 1) first = total(o.l2);
    out.steps = step;
    out.orders = -std::log10(total(o.l2) / first);
    if (out.orders >= orders) break;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace
}  // namespace freeflight

int main(int argc, char** argv) {
  using namespace freeflight;
  std::array<int, 3> cells{100, 25, 2};
  if (argc >= 4)
    for (int d = 0; d < 3; ++d) cells[d] = std::atoi(argv[1 + d]);
  const double orders = argc >= 5 ? std::atof(argv[4]) : 6.0;
  const int threads = argc >= 6 ? std::atoi(argv[5]) : 1;
  omp_set_num_threads(threads);
  std::printf("ramp %d x %d x %d, %g orders, %d threads\n", cells[0], cells[1], cells[2], orders, threads);
  for (const auto& s : flow::smoother_names) {
    const auto o = run(cells, orders, s.value);
    std::printf("  %-14s %5ld steps (%.2f orders)  %.2f s\n", std::string(s.name).c_str(), o.steps, o.orders,
                o.seconds);
  }
  return 0;
}
