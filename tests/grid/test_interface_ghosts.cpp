#include <gtest/gtest.h>

#include "grid/block_split.hpp"
#include "grid/derived_block.hpp"
#include "grid/generators.hpp"
#include "grid/interface_detection.hpp"
#include "grid/interface_ghosts.hpp"
#include "grid/metrics.hpp"

using namespace freeflight;
using namespace freeflight::grid;

TEST(InterfaceGhosts, PiecesGetTheirNeighboursVerticesInEveryOrientation) {
  // Pieces of a curved parent whose ghost vertices were extrapolated on their own (wrong at a cut, as the
  // grid bends) get the parent's vertices back from their neighbours, whatever the orientation of one.
  WavyBoxParams w;
  w.cells = {8, 4, 4};
  w.amplitude = 0.05;
  const StructuredBlock parent = make_wavy_box(w);
  const std::vector<std::array<int, 3>> sizes{parent.cells()};
  const auto pieces = split_blocks(sizes, 64);
  ASSERT_EQ(pieces.size(), 2u);  // i 0..4 and 4..8
  for (const IndexTransform& t : proper_orientations()) {
    std::vector<StructuredBlock> blocks;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      StructuredBlock b = extract_cells(parent, pieces[p].cells, "piece", int(p));
      extrapolate_ghost_vertices(b);
      blocks.push_back(b);
    }
    blocks[1] = reoriented(blocks[1], t);
    const IndexTransform m = anchored(t, {4, 4, 4});  // piece 1 is 4 x 4 x 4 cells
    // Before: piece 0's ghost vertices beyond the cut are extrapolated, off the parent's by the curvature.
    EXPECT_GT(norm(blocks[0].vertex(6, 2, 2) - parent.vertex(6, 2, 2)), 1e-4);
    const auto entries = find_interfaces(blocks, nullptr, 1e-6);
    ASSERT_EQ(entries.size(), 2u);
    copy_interface_ghost_vertices(blocks, entries);
    for (int k = 0; k <= 4; ++k)
      for (int j = 0; j <= 4; ++j)
        for (int g = 1; g <= 2; ++g) {
          EXPECT_EQ(norm(blocks[0].vertex(4 + g, j, k) - parent.vertex(4 + g, j, k)), 0.0);
          const auto a = m.vertex({-g, j, k});  // piece 1's ghosts beyond its (old) imin face
          EXPECT_EQ(norm(blocks[1].vertex(a[0], a[1], a[2]) - parent.vertex(4 - g, j, k)), 0.0);
        }
    // So the ghost cells over the cut have the parent's volumes.
    const BlockMetrics m0 = compute_metrics(blocks[0]);
    const BlockMetrics mp = compute_metrics(parent);
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j) EXPECT_NEAR(m0.volume(4, j, k), mp.volume(4, j, k), 1e-16);
  }
}

TEST(InterfaceGhosts, PeriodicTranslation) {
  BoxParams p;
  p.cells = {3, 2, 4};
  p.hi = {1, 1, 2};
  p.clustering[2] = {ClusterEnd::both, 0.05};
  std::vector<StructuredBlock> blocks{make_box(p)};
  BlockInterface f;
  f.side = Side::kmin;
  f.cells = {{0, 0, 0}, {3, 2, 1}};
  f.to_donor.offset = {0, 0, 4};
  f.translation = {0, 0, -2};
  const std::vector<BlockInterface> entries{f, reversed(f)};
  copy_interface_ghost_vertices(blocks, entries);
  // Below z = 0 the ghost layers repeat the top cells (clustered: thinner than extrapolation gives).
  EXPECT_NEAR(blocks[0].vertex(1, 1, -1).z, blocks[0].vertex(1, 1, 3).z - 2, 1e-15);
  EXPECT_NEAR(blocks[0].vertex(1, 1, -2).z, blocks[0].vertex(1, 1, 2).z - 2, 1e-15);
  EXPECT_NEAR(blocks[0].vertex(2, 0, 6).z, blocks[0].vertex(2, 0, 2).z + 2, 1e-15);
  EXPECT_NEAR(blocks[0].vertex(2, 0, 5).z - 2, 0.05 * 2, 1e-12);  // the first spacing, from the bottom
}
