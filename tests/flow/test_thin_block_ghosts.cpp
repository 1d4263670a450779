// A block one cell thick between two symmetry planes (a two-dimensional case): the second ghost layer of
// each plane mirrors the one cell, never the opposite plane's ghost. Before the fix it read whatever the
// last fill had left there, so a run depended on its history: an output (one more fill) or a restart
// (ghosts from the free stream) changed the following steps.

#include <gtest/gtest.h>

#include "flow/boundary.hpp"
#include "flow/flow_block.hpp"
#include "flow/gas.hpp"
#include "flow/solver.hpp"
#include "flow_test_grids.hpp"

using namespace freeflight;
using namespace freeflight::flow;

TEST(ThinBlockGhosts, SymmetryFillDoesNotDependOnTheLastFill) {
  FlowBlock fb;
  fb.grid = flow::testing::perturbed_box({4, 3, 1}, 0.0);
  fb.boundaries = flow::testing::all_round(BcKind::symmetry, {4, 3, 1});
  const Vec5 w_inf = freestream_primitive(0.7, 0.1, 0.0, 1.4);
  initialise_block(fb, w_inf, 1.4);
  // A state with a spanwise velocity, so a mirror image differs from its source.
  for_each_index(fb.grid.cell_box(), [&](int i, int j, int k) {
    const Vec5 w{1.0 + 0.1 * i, 0.3, 0.1 * j, 0.05 + 0.01 * i, 0.7 + 0.02 * j};
    put5(fb.q, i, j, k, to_conserved(w, 1.4));
  });
  compute_primitives(fb, 1.4);
  apply_boundaries(fb, w_inf, 1.4);
  const GhostedArray<double> once = fb.w;
  // Spoil every ghost value, then fill again: the same ghosts (the fill reads interior cells only).
  LargeVector<double>& w = fb.w.storage();
  for (double& v : w) v += 0.25;
  compute_primitives(fb, 1.4);
  apply_boundaries(fb, w_inf, 1.4);
  for_each_index(fb.w.layout().interior(), [&](int i, int j, int) {
    for (int g = 1; g <= 2; ++g)
      for (int c = 0; c < 5; ++c) {
        EXPECT_EQ(fb.w(i, j, -g, c), once(i, j, -g, c)) << i << " " << j << " layer " << g;
        EXPECT_EQ(fb.w(i, j, g, c), once(i, j, g, c)) << i << " " << j << " layer " << g;
      }
  });
}
