// Cost of one Newton sub-iteration of the implicit flow solver on a 64^3-cell block (issue 3,
// "Performance"): primitives and boundary conditions, residual (MUSCL + Roe or Steger-Warming), the
// right-hand side of BDF2, the Steger-Warming Jacobians and inverted diagonal blocks, one symmetric
// Gauss-Seidel sweep and the update - the phases advance_step (src/flow/time_stepper.cpp) runs per
// sub-iteration. Reported as "us_per_cell": microseconds per cell per sub-iteration (wall clock), at 1
// and 2 OpenMP threads, with each Gauss-Seidel ordering (flow/smoother.hpp): lexicographic runs on one
// thread whatever the count, wavefront and red_black use the threads. The "phase" benchmarks time the
// parts alone on one thread, "sweep" the symmetric sweep alone per ordering and thread count.
// Repetitions (--benchmark_repetitions=N, best with --benchmark_enable_random_interleaving=true on a
// shared machine) add "min" and "max" rows to the median; the machine's load average (/proc/loadavg)
// is printed with the context before the run and on stderr after it.
//
// The grid is the wavy box (non-orthogonal, non-planar faces: general metrics) with far field all
// round, and the state a smooth, O(10 %) perturbation of a Mach 0.8 stream, so the limiter, both flux
// schemes and the far-field branches see ordinary data rather than a uniform field.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

#include <fstream>
#include <iostream>
#include <string>

#include "flow/flow_block.hpp"
#include "flow/gas.hpp"
#include "flow/solver.hpp"
#include "wavy_block.hpp"

namespace freeflight {
namespace {

constexpr int cells_per_side = 64;
constexpr double gam = 1.4;

double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string line;
  std::getline(in, line);
  return line.empty() ? "unknown" : line;
}

constexpr flow::Smoother smoother_of(std::int64_t arg) { return static_cast<flow::Smoother>(arg); }

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Times the benchmark loop itself: wall clock and the process's CPU time (all threads), per cell and
// iteration, in microseconds. On a shared machine the wall figure includes waiting for a core; at one
// thread the CPU figure is what an idle core would take.
class PerCellTimer {
 public:
  PerCellTimer() : m_wall0(std::chrono::steady_clock::now()), m_cpu0(process_cpu_seconds()) {}
  void report(benchmark::State& state, double cells) const {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_wall0).count();
    const double cpu = process_cpu_seconds() - m_cpu0;
    const double per = 1e6 / (cells * double(state.iterations()));
    state.counters["us_per_cell"] = wall * per;
    state.counters["cpu_us_per_cell"] = cpu * per;
  }

 private:
  std::chrono::steady_clock::time_point m_wall0;
  double m_cpu0;
};

flow::FlowBlock make_block(const Vec5& w_inf, int n = cells_per_side) {
  return make_wavy_block(w_inf, n, gam);
}

void newton_sub_iteration(benchmark::State& state) {
  const flow::Scheme scheme = state.range(0) == 0 ? flow::Scheme::roe : flow::Scheme::steger_warming;
  const int threads = int(state.range(1));
  const flow::Smoother smoother = smoother_of(state.range(2));
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(threads);

  const Vec5 w_inf = flow::freestream_primitive(0.8, 0.05, 0.03, gam);
  flow::FlowBlock fb = make_block(w_inf);
  flow::Numerics num;
  num.scheme = scheme;
  num.flux.gamma = gam;
  const flow::TimeCoefficients tc = flow::time_coefficients(flow::Integrator::bdf2, true, 1.0);
  const double dt = 0.02;  // acoustic CFL ~1 on these cells: an ordinary unsteady step

  const PerCellTimer timer;
  for (auto _ : state) {
    flow::compute_primitives(fb, gam);
    flow::apply_boundaries(fb, w_inf, gam);
    flow::compute_residual(fb, num);
    flow::compute_time_steps(fb, gam, 0.0, dt);
    flow::compute_rhs(fb, tc, true);
    flow::assemble_implicit(fb, gam, tc.c0);
    benchmark::DoNotOptimize(flow::sgs_solve(fb, 1, 0.0, smoother));
    benchmark::DoNotOptimize(flow::apply_update(fb, gam));
    benchmark::ClobberMemory();
  }
  timer.report(state, double(fb.grid.cell_count()));
  state.SetLabel(std::string(scheme == flow::Scheme::roe ? "roe " : "steger_warming ") +
                 std::string(name_of(smoother)));
  omp_set_num_threads(saved_threads);
}

// The phases one at a time, on one thread (where the time goes; the state is not updated).
enum Phase : int { bcs = 0, residual = 1, jacobians = 2, sweep = 3 };

void phase(benchmark::State& state) {
  const Phase ph = static_cast<Phase>(state.range(0));
  const flow::Scheme scheme = state.range(1) == 0 ? flow::Scheme::roe : flow::Scheme::steger_warming;
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Vec5 w_inf = flow::freestream_primitive(0.8, 0.05, 0.03, gam);
  flow::FlowBlock fb = make_block(w_inf, int(state.range(2)));
  flow::Numerics num;
  num.scheme = scheme;
  num.flux.gamma = gam;
  const flow::TimeCoefficients tc = flow::time_coefficients(flow::Integrator::bdf2, true, 1.0);
  flow::compute_primitives(fb, gam);
  flow::apply_boundaries(fb, w_inf, gam);
  flow::compute_residual(fb, num);
  flow::compute_time_steps(fb, gam, 0.0, 0.02);
  flow::compute_rhs(fb, tc, true);
  flow::assemble_implicit(fb, gam, tc.c0);
  const PerCellTimer timer;
  for (auto _ : state) {
    switch (ph) {
      case bcs:
        flow::compute_primitives(fb, gam);
        flow::apply_boundaries(fb, w_inf, gam);
        break;
      case residual:
        flow::compute_residual(fb, num);
        flow::compute_time_steps(fb, gam, 0.0, 0.02);
        flow::compute_rhs(fb, tc, true);
        break;
      case jacobians:
        flow::assemble_implicit(fb, gam, tc.c0);
        break;
      case sweep:
        benchmark::DoNotOptimize(flow::sgs_solve(fb, 1, 0.0));
        break;
    }
    benchmark::ClobberMemory();
  }
  timer.report(state, double(fb.grid.cell_count()));
  static const char* names[] = {"primitives+bcs", "residual+rhs", "jacobians+diagonal", "sgs sweep"};
  state.SetLabel(names[ph]);
  omp_set_num_threads(saved_threads);
}

BENCHMARK(phase)
    ->ArgNames({"phase", "scheme", "n"})
    ->Args({bcs, 0, 64})
    ->Args({residual, 0, 64})
    ->Args({residual, 1, 64})
    ->Args({jacobians, 0, 64})
    ->Args({sweep, 0, 64})
    ->Args({residual, 0, 12})
    ->Args({jacobians, 0, 12})
    ->Args({sweep, 0, 12})
    ->ComputeStatistics("min", min_of)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The symmetric sweep alone (one sgs_solve sweep from dQ = 0) per ordering and thread count.
void symmetric_sweep_alone(benchmark::State& state) {
  const flow::Smoother smoother = smoother_of(state.range(0));
  const int threads = int(state.range(1));
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(threads);
  const Vec5 w_inf = flow::freestream_primitive(0.8, 0.05, 0.03, gam);
  flow::FlowBlock fb = make_block(w_inf, int(state.range(2)));
  flow::Numerics num;
  num.flux.gamma = gam;
  const flow::TimeCoefficients tc = flow::time_coefficients(flow::Integrator::bdf2, true, 1.0);
  flow::compute_primitives(fb, gam);
  flow::apply_boundaries(fb, w_inf, gam);
  flow::compute_residual(fb, num);
  flow::compute_time_steps(fb, gam, 0.0, 0.02);
  flow::compute_rhs(fb, tc, true);
  flow::assemble_implicit(fb, gam, tc.c0);
  const PerCellTimer timer;
  for (auto _ : state) {
    benchmark::DoNotOptimize(flow::sgs_solve(fb, 1, 0.0, smoother));
    benchmark::ClobberMemory();
  }
  timer.report(state, double(fb.grid.cell_count()));
  state.SetLabel(std::string(name_of(smoother)));
  omp_set_num_threads(saved_threads);
}

constexpr std::int64_t lex = std::int64_t(flow::Smoother::lexicographic);
constexpr std::int64_t wave = std::int64_t(flow::Smoother::wavefront);
constexpr std::int64_t rb = std::int64_t(flow::Smoother::red_black);

BENCHMARK(symmetric_sweep_alone)
    ->ArgNames({"smoother", "threads", "n"})
    ->Args({lex, 1, 64})
    ->Args({wave, 1, 64})
    ->Args({wave, 2, 64})
    ->Args({rb, 1, 64})
    ->Args({rb, 2, 64})
    ->ComputeStatistics("min", min_of)
    ->ComputeStatistics("max", max_of)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(newton_sub_iteration)
    ->ArgNames({"scheme", "threads", "smoother"})
    ->Args({0, 1, lex})
    ->Args({0, 2, lex})
    ->Args({0, 1, wave})
    ->Args({0, 2, wave})
    ->Args({0, 1, rb})
    ->Args({0, 2, rb})
    ->Args({1, 1, lex})
    ->Args({1, 2, lex})
    ->Args({1, 2, wave})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0)
    ->ComputeStatistics("min", min_of)
    ->ComputeStatistics("max", max_of);

}  // namespace
}  // namespace freeflight

int main(int argc, char** argv) {
  benchmark::AddCustomContext("loadavg_before", freeflight::load_average());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::cerr << "loadavg after: " << freeflight::load_average() << "\n";
  return 0;
}
