#include "isentropic_vortex.hpp"

#include <chrono>
#include <limits>

#include <numbers>

#include "grid/metrics.hpp"

namespace freeflight::verification {

namespace {

// x = half g(s), g(s) = s - c sin(pi s) / pi for s in [-1, 1]: spacing half (1 - c) 2/n at the centre and
// half (1 + c) 2/n at the faces, and g' = 1 - c cos(pi s) is smooth across the periodic seam s = +-1, so
// the cells on either side of it have the same size and the periodic grid is smooth everywhere.
double stretch(double s, double c) { return s - c * std::sin(std::numbers::pi * s) / std::numbers::pi; }

}  // namespace

grid::StructuredBlock periodic_stretched_box(const VortexRun& run, int n) {
  grid::StructuredBlock b("vortex", 0, {n, n, run.nk}, "isentropic vortex box");
  for (int k = 0; k <= run.nk; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        b.set_vertex(i, j, k,
                     {run.half * stretch(2.0 * i / n - 1.0, run.stretch),
                      run.half * stretch(2.0 * j / n - 1.0, run.stretch), run.depth * k / run.nk});
  grid::extrapolate_ghost_vertices(b);
  grid::validate_geometry(b, grid::compute_metrics(b));
  return b;
}

VortexSetUp set_up_vortex(const VortexRun& run, int n) {
  const double gamma = run.vortex.gamma;
  VortexSetUp out;
  out.blocks.resize(1);
  flow::FlowBlock& fb = out.blocks[0];
  fb.grid = periodic_stretched_box(run, n);
  // Periodic on all six faces: each direction a self-interface shifted by the box's period.
  const std::vector<grid::BlockInterface> periodic = flow::periodic_in_every_direction(0, fb.grid);
  const std::array<int, 3> all_cells[1] = {fb.grid.cells()};
  fb.motion = run.motion;
  out.w_inf = {1.0, run.vortex.stream.x, run.vortex.stream.y, run.vortex.stream.z, 1.0 / gamma};
  flow::initialise_block(fb, out.w_inf, gamma);
  const parallel::BlockDistribution one_rank =
      parallel::distribute_blocks(std::vector<std::int64_t>{1}, 1, 0);
  flow::BlockHalos vertex_halos(
      flow::build_halo_plan(flow::HaloKind::vertices, all_cells, periodic, one_rank));
  flow::connect_ghost_vertices(out.blocks, vertex_halos);
  out.halos = flow::BlockHalos(flow::build_halo_plan(flow::HaloKind::cells, all_cells, periodic, one_rank));
  // The initial condition: the exact vortex at the cell centroids (t = 0: grid and inertial frames agree).
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    flow::put5(fb.q, i, j, k,
               flow::to_conserved(run.vortex.primitive(fb.metrics.centroid(i, j, k), 0.0), gamma));
  });
  fb.q_n = fb.q;
  fb.q_nm1 = fb.q;
  return out;
}

VortexError run_vortex(const VortexRun& run, int n, int steps) {
  const auto t0 = std::chrono::steady_clock::now();
  const double gamma = run.vortex.gamma;
  VortexSetUp set_up = set_up_vortex(run, n);
  std::vector<flow::FlowBlock>& blocks = set_up.blocks;
  flow::FlowBlock& fb = blocks[0];
  flow::BlockHalos& halos = set_up.halos;
  const Vec5 w_inf = set_up.w_inf;

  flow::Numerics num = run.numerics;
  num.flux.gamma = gamma;  // the vortex's gamma is the run's
  flow::StepControls ctl;
  ctl.dt = run.t_end / steps;
  ctl.newton = run.newton;
  ctl.inner = run.inner;
  flow::StepState st;
  flow::PhaseTimes times;
  VortexError err;
  // The pinned translation leaves the vertices in the grid frame: a centroid x_c is at x_c + V t inertially.
  auto exact_at = [&](int i, int j, int k) {
    return run.vortex.primitive(fb.metrics.centroid(i, j, k) + st.time * run.motion.velocity, st.time);
  };
  for (int s = 0; s < steps; ++s) {
    const flow::StepOutcome o =
        flow::advance_step(blocks, halos, num, flow::Integrator::bdf2, ctl, w_inf, st, times);
    if (o.failed) {
      err.l2 = err.l1 = err.linf = std::numeric_limits<double>::infinity();
      return err;
    }
    // How far from the free stream the exact solution is next to the periodic seams (the first and last
    // cells in i and j): the periodic images of the isolated vortex are felt only through this.
    for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
      if (i != 0 && i != n - 1 && j != 0 && j != n - 1) return;
      const Vec5 w = exact_at(i, j, k);
      for (int c = 0; c < 5; ++c) err.seam = std::max(err.seam, std::abs(w[c] - w_inf[c]));
    });
  }

  double vol = 0.0;
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    const double v = fb.metrics.volume(i, j, k);
    const double e = fb.q(i, j, k, 0) - exact_at(i, j, k)[0];
    err.l2 += v * e * e;
    err.l1 += v * std::abs(e);
    err.linf = std::max(err.linf, std::abs(e));
    vol += v;
  });
  err.l2 = std::sqrt(err.l2 / vol);
  err.l1 /= vol;
  err.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return err;
}

}  // namespace freeflight::verification
