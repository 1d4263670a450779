#pragma once
// Small grids for the flow tests: a smoothly perturbed, stretched, non-orthogonal box.
#include <cmath>

#include "flow/flow_block.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::flow::testing {

inline grid::StructuredBlock perturbed_box(std::array<int, 3> n, double amplitude = 0.08) {
  grid::StructuredBlock b("perturbed", 0, n, "test");
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const double s = double(i) / n[0], t = double(j) / n[1], r = double(k) / n[2];
        const double xs = s * s * 0.5 + s * 0.5;  // stretched
        const double pi = 3.14159265358979;
        const Vec3 x{xs + amplitude * std::sin(2 * pi * t) * std::sin(pi * r) + 0.3 * t,
                     t + amplitude * std::sin(2 * pi * s) * std::cos(pi * r) + 0.1 * r,
                     0.8 * r + amplitude * std::sin(pi * s) * std::sin(2 * pi * t)};
        b.set_vertex(i, j, k, x);
      }
  grid::extrapolate_ghost_vertices(b);
  return b;
}

inline std::vector<BoundaryRegion> all_round(BcKind kind, std::array<int, 3> n) {
  std::vector<BoundaryRegion> v;
  for (int s = 0; s < 6; ++s) v.push_back({kind, static_cast<Side>(s), IndexBox{{0, 0, 0}, n}});
  return v;
}

}  // namespace freeflight::flow::testing
