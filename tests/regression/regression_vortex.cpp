// regression_vortex: the regression tier's unsteady case (tests/regression/README.md), a small driver
// because a deck cannot start from the isentropic vortex. It is verification/vortex's set-up (its
// IsentropicVortex, VortexRun and periodic box, compiled in from there) on one grid: Yee's vortex
// (beta 5) in a stream (0.5, 0.2, 0.15) across a 32 x 32 x 1 periodic, stretched box that translates
// (grid speed (0.1, -0.1, 0.3)) and rotates (0.25 rad per unit time about z), BDF2, 8 steps of 0.25 to
// t = 2 (the vortex drifts one core radius through the grid while the grid turns 0.5 rad), 6 Newton
// sub-iterations of 6 sweeps. It writes the conserved variables of every interior cell, unaveraged, as a
// Plot3D function file (io::write_plot3d_function): OUTPUT_DIR/vortex_000008.f.
//
//   regression_vortex OUTPUT_DIR [--limiter first_order|minmod|van_albada] [--smoother NAME]
//
// The options exist for the tier's own checks: another smoother must pass against the reference, another
// limiter must fail. Exit status: 0 written, 1 the run failed, 2 bad arguments.
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/enum_names.hpp"
#include "io/plot3d_solution.hpp"
#include "isentropic_vortex.hpp"

namespace fs = std::filesystem;
using namespace freeflight;

namespace {

constexpr int cells_per_side = 32;
constexpr int steps = 8;

verification::VortexRun regression_run() {
  verification::VortexRun r;  // verification/vortex/vortex_order.cpp's study()
  r.vortex.stream = {0.5, 0.2, 0.15};
  r.motion.velocity = {0.1, -0.1, 0.3};
  r.motion.omega = {0.0, 0.0, 0.25};
  r.motion.point = {0.3, -0.2, 0.1};
  r.nk = 1;  // the flow is two-dimensional plus a uniform w, exactly periodic in z: one cell across
  r.t_end = 2.0;
  r.vortex.centre0 = {-0.5 * r.t_end * (r.vortex.stream.x - r.motion.velocity.x),
                      -0.5 * r.t_end * (r.vortex.stream.y - r.motion.velocity.y), 0.0};
  // 6 Newton sub-iterations of 6 sweeps (the study's 4 x 4 leaves the sub-iterations unconverged at
  // ~1e-4, which would hide a physics change of that size): another smoother then changes the answer by
  // ~1e-7 of each variable's scale (measured: tests/regression/README.md).
  r.newton = 6;
  r.inner = 6;
  return r;
}

// The run of verification/vortex/isentropic_vortex.cpp (run_vortex), keeping the field instead of its
// error norms.
int run(const verification::VortexRun& run, const fs::path& out) {
  const double gamma = run.vortex.gamma;
  verification::VortexSetUp set_up = verification::set_up_vortex(run, cells_per_side);
  std::vector<flow::FlowBlock>& blocks = set_up.blocks;
  flow::FlowBlock& fb = blocks[0];
  flow::BlockHalos& halos = set_up.halos;
  const Vec5 w_inf = set_up.w_inf;

  flow::Numerics num = run.numerics;
  num.flux.gamma = gamma;
  flow::StepControls ctl;
  ctl.dt = run.t_end / steps;
  ctl.newton = run.newton;
  ctl.inner = run.inner;
  flow::StepState st;
  flow::PhaseTimes times;
  for (int s = 0; s < steps; ++s) {
    const flow::StepOutcome o =
        flow::advance_step(blocks, halos, num, flow::Integrator::bdf2, ctl, w_inf, st, times);
    if (o.failed) {
      std::fprintf(stderr, "regression_vortex: step %d failed\n", s + 1);
      return 1;
    }
  }
  const io::Plot3dFunctionBlock field{fb.grid.cells(), std::as_const(fb.q).view()};
  fs::create_directories(out);
  io::write_plot3d_function(out / fmt::format("vortex_{:06d}.f", steps), std::span(&field, 1), {});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2 || argc % 2 != 0)
      throw std::invalid_argument("usage: regression_vortex OUTPUT_DIR [--limiter NAME] [--smoother NAME]");
    verification::VortexRun r = regression_run();
    for (int a = 2; a + 1 < argc; a += 2) {
      const std::string flag = argv[a], value = argv[a + 1];
      if (flag == "--limiter" && value_named<flow::Limiter>(value))
        r.numerics.limiter = *value_named<flow::Limiter>(value);
      else if (flag == "--smoother" && value_named<flow::Smoother>(value))
        r.numerics.smoother = *value_named<flow::Smoother>(value);
      else
        throw std::invalid_argument(fmt::format("bad option {} {}", flag, value));
    }
    return run(r, argv[1]);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "regression_vortex: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regression_vortex: error: %s\n", e.what());
    return 1;
  }
}
