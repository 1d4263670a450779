#pragma once
// The block the flow benchmarks time: the wavy box (non-orthogonal, non-planar faces: general metrics)
// with far field all round, holding a smooth, O(10 %) perturbation of the stream w_inf, so that the
// limiter, both flux schemes and the far-field branches see ordinary data rather than a uniform field.

#include <cmath>

#include "flow/flow_block.hpp"
#include "flow/gas.hpp"
#include "grid/generators.hpp"

namespace freeflight {

inline flow::FlowBlock make_wavy_block(const Vec5& w_inf, int n, double gamma) {
  grid::WavyBoxParams p;
  p.cells = {n, n, n};
  p.lo = {-1.0, -1.0, -1.0};
  p.hi = {1.0, 1.0, 1.0};
  flow::FlowBlock fb;
  fb.grid = grid::make_wavy_box(p);
  for (int s = 0; s < 6; ++s)
    fb.boundaries.push_back({flow::BcKind::farfield, static_cast<flow::Side>(s), fb.grid.cell_box()});
  flow::initialise_block(fb, w_inf, gamma);
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    const Vec3 x = fb.metrics.centroid(i, j, k);
    const double bump = 0.1 * std::sin(3.0 * x.x) * std::cos(2.0 * x.y) * std::cos(2.5 * x.z);
    Vec5 w = w_inf;
    w[flow::p_rho] *= 1.0 + bump;
    w[flow::p_u] += 0.5 * bump;
    w[flow::p_v] -= 0.3 * bump;
    w[flow::p_p] *= 1.0 + 1.4 * bump;
    flow::put5(fb.q, i, j, k, flow::to_conserved(w, gamma));
  });
  fb.q_n = fb.q;
  fb.q_nm1 = fb.q;
  return fb;
}

}  // namespace freeflight
