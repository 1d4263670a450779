// Instructions per cell of each phase of a Newton sub-iteration (issue 12: "report instructions per
// cell"), counted by callgrind rather than timed, so the figure does not depend on the machine's load.
// Run it under valgrind with the collection off at start (bench/flow/instructions-per-cell does):
//   valgrind --tool=callgrind --collect-atstart=no phase_instructions [cells per side]
// Each phase runs once untimed (warm-up), then once between CALLGRIND_TOGGLE_COLLECT marks followed by a
// dump named after the phase; the script divides each dump's instruction count by the cell count. Outside
// valgrind the marks do nothing and the program only runs the phases.
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "flow/solver.hpp"
#include "wavy_block.hpp"

namespace {

constexpr double gam = 1.4;

template <class F>
void count(const char* name, F&& phase) {
  phase();  // warm-up: first touch of pages, scratch sized
  CALLGRIND_TOGGLE_COLLECT;
  phase();
  CALLGRIND_TOGGLE_COLLECT;
  CALLGRIND_DUMP_STATS_AT(name);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace freeflight;
  const int n = argc > 1 ? std::atoi(argv[1]) : 64;
  if (n < 4 || n > 256) {
    std::fprintf(stderr, "phase_instructions: cells per side %d, expected 4 to 256\n", n);
    return 2;
  }
  const Vec5 w_inf = flow::freestream_primitive(0.8, 0.05, 0.03, gam);
  flow::FlowBlock fb = make_wavy_block(w_inf, n, gam);
  flow::Numerics num;
  num.flux.gamma = gam;
  const flow::TimeCoefficients tc = flow::time_coefficients(flow::Integrator::bdf2, true, 1.0);
  count("primitives+bcs", [&] {
    flow::compute_primitives(fb, gam);
    flow::apply_boundaries(fb, w_inf, gam);
  });
  count("residual", [&] { flow::compute_residual(fb, num); });
  count("time_steps+rhs", [&] {
    flow::compute_time_steps(fb, gam, 0.0, 0.02);
    flow::compute_rhs(fb, tc, true);
  });
  count("jacobians+diagonal", [&] { flow::assemble_implicit(fb, gam, tc.c0); });
  count("symmetric_sweep", [&] { flow::sgs_solve(fb, 1, 0.0); });
  count("update", [&] { flow::apply_update(fb, gam); });
  std::printf("cells %lld\n", static_cast<long long>(fb.grid.cell_count()));
  return 0;
}
