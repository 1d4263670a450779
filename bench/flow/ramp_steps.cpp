// Steps a steady ramp (Mach 2 over 15 deg, the examples/ramp set-up: CFL 10, 40 from step 20, 200 from
// step 60, 4 sweeps per step) needs to drop its residual by N orders, with each Gauss-Seidel ordering:
// the convergence side of the smoother comparison (README "Threads"). Not a Google Benchmark: it
// counts steps; the wall time it prints is one run's.
//   ramp_steps [ni nj nk] [orders] [threads]
// With "reuse" after the threads: the same ramp (lexicographic sweeps) with the implicit operator rebuilt
// every 1, 2, 3, 5 sub-iterations and with the stall rule (flow/operator_reuse.hpp), each run `repeats`
// times in turn (side by side: the machine's load is shared alike), the wall time as min / median / max.
//   ramp_steps ni nj nk orders threads reuse [repeats]
// With "planar": the two-dimensional path (flow/planar.hpp) against the three-dimensional one on the same
// ramp (nk = 1 for it to apply), alternated `repeats` times; steps, time and time per cell and sub-iteration.
//   ramp_steps ni nj 1 orders threads planar [repeats]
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
  double cpu_seconds = 0.0;  // the process's CPU time: less sensitive than the wall to a shared machine
  bool failed = false;
  long sub_iterations = 0, builds = 0, reuses = 0;
  double jacobian_seconds = 0.0;
};

Outcome run(std::array<int, 3> cells, double orders, flow::Smoother smoother,
            const flow::OperatorReusePolicy& reuse_policy = {}, bool quiet = false,
            bool two_dimensional = true) {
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
  num.two_dimensional = two_dimensional;
  flow::StepControls base;
  base.cfl = 10.0;
  base.inner = 4;
  base.reuse = reuse_policy;
  flow::OperatorReuse reuse;
  const std::vector<flow::ScheduleEntry> schedule = {{20, {}, 40.0, {}, {}, {}, {}, {}},
                                                     {60, {}, 200.0, {}, {}, {}, {}, {}}};
  flow::StepState state;
  flow::PhaseTimes times;
  flow::BlockHalos halos;  // one block, no interfaces
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  double first = 0.0;
  Outcome out;
  for (long step = 1; step <= 5000; ++step) {
    const flow::StepOutcome o =
        flow::advance_step(blocks, halos, num, flow::Integrator::steady,
                           flow::controls_at(base, schedule, step), w_inf, state, times, {}, nullptr, &reuse);
    if (o.failed) {
      if (!quiet) std::printf("  %s failed at step %ld\n", std::string(name_of(smoother)).c_str(), step);
      out.failed = true;
      out.steps = step;
      break;
    }
    if (step == 1) first = total(o.l2);
    out.steps = step;
    out.orders = -std::log10(total(o.l2) / first);
    if (out.orders >= orders) break;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  out.sub_iterations = times.sub_iterations;
  out.builds = times.operator_builds;
  out.reuses = times.operator_reuses;
  out.jacobian_seconds = times.jacobians;
  return out;
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

// The reuse comparison: every variant once per round, `repeats` rounds.
void compare_reuse(std::array<int, 3> cells, double orders, int repeats) {
  struct Variant {
    const char* name;
    flow::OperatorReusePolicy policy;
  };
  auto policy = [](int every, double stall) {
    flow::OperatorReusePolicy p;
    p.rebuild_every = every;
    p.rebuild_on_stall = stall;
    return p;
  };
  const std::vector<Variant> variants = {{"every 1", policy(1, 0.0)},
                                         {"every 2", policy(2, 0.0)},
                                         {"every 3", policy(3, 0.0)},
                                         {"every 5", policy(5, 0.0)},
                                         {"every 5, stall 1", policy(5, 1.0)},
                                         {"every 20, stall 1", policy(20, 1.0)},
                                         {"every 100, stall 0.98", policy(100, 0.98)}};
  std::vector<Outcome> first(variants.size());
  std::vector<std::vector<double>> wall(variants.size()), cpu(variants.size());
  std::printf("load before: %s\n", load_average().c_str());
  for (int r = 0; r < repeats; ++r)
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const Outcome o = run(cells, orders, flow::Smoother::lexicographic, variants[v].policy, true);
      if (r == 0) first[v] = o;
      wall[v].push_back(o.seconds);
      cpu[v].push_back(o.cpu_seconds);
    }
  std::printf("load after:  %s\n", load_average().c_str());
  std::printf("  %-22s %6s %8s %7s %7s  %-26s %-26s %s\n", "operator rebuilt", "steps", "sub-its", "builds",
              "reuses", "wall s min / median / max", "CPU s min / median / max", "jacobians s");
  auto three = [](std::vector<double> t) {
    std::sort(t.begin(), t.end());
    char b[64];
    std::snprintf(b, sizeof b, "%.2f / %.2f / %.2f", t.front(), t[t.size() / 2], t.back());
    return std::string(b);
  };
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const Outcome& o = first[v];
    if (o.failed) {
      std::printf("  %-22s failed at step %ld (a non-physical update)\n", variants[v].name, o.steps);
      continue;
    }
    std::printf("  %-22s %6ld %8ld %7ld %7ld  %-26s %-26s %.2f\n", variants[v].name, o.steps,
                o.sub_iterations, o.builds, o.reuses, three(wall[v]).c_str(), three(cpu[v]).c_str(),
                o.jacobian_seconds);
  }
}

std::string three_of(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  char b[64];
  std::snprintf(b, sizeof b, "%.3f / %.3f / %.3f", t.front(), t[t.size() / 2], t.back());
  return std::string(b);
}

// The planar comparison: both paths once per round, `repeats` rounds.
void compare_planar(std::array<int, 3> cells, double orders, int repeats) {
  const double n = double(cells[0]) * cells[1] * cells[2];
  std::vector<double> wall[2], cpu[2], per_cell[2];
  Outcome first[2];
  std::printf("load before: %s\n", load_average().c_str());
  for (int r = 0; r < repeats; ++r)
    for (int two_d = 1; two_d >= 0; --two_d) {
      const Outcome o = run(cells, orders, flow::Smoother::lexicographic, {}, true, two_d == 1);
      if (r == 0) first[two_d] = o;
      wall[two_d].push_back(o.seconds);
      cpu[two_d].push_back(o.cpu_seconds);
      per_cell[two_d].push_back(1e6 * o.cpu_seconds / (n * double(o.sub_iterations)));
    }
  std::printf("load after:  %s\n", load_average().c_str());
  for (int two_d = 1; two_d >= 0; --two_d) {
    const Outcome& o = first[two_d];
    std::printf(
        "  %-18s %5ld steps (%.2f orders)  wall s %s  CPU s %s  CPU us per cell per sub-iteration %s\n",
        two_d ? "two-dimensional" : "three-dimensional", o.steps, o.orders, three_of(wall[two_d]).c_str(),
        three_of(cpu[two_d]).c_str(), three_of(per_cell[two_d]).c_str());
  }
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
  if (argc >= 7 && std::string(argv[6]) == "reuse") {
    compare_reuse(cells, orders, argc >= 8 ? std::max(1, std::atoi(argv[7])) : 3);
    return 0;
  }
  if (argc >= 7 && std::string(argv[6]) == "planar") {
    compare_planar(cells, orders, argc >= 8 ? std::max(1, std::atoi(argv[7])) : 3);
    return 0;
  }
  for (const auto& s : flow::smoother_names) {
    const auto o = run(cells, orders, s.value);
    std::printf("  %-14s %5ld steps (%.2f orders)  %.2f s\n", std::string(s.name).c_str(), o.steps, o.orders,
                o.seconds);
  }
  return 0;
}
