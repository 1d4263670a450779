#include <gtest/gtest.h>

#include <stdexcept>

#include "grid/derived_block.hpp"
#include "grid/generators.hpp"
#include "grid/metrics.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {
StructuredBlock wavy() {
  WavyBoxParams p;
  p.cells = {5, 4, 3};
  return make_wavy_box(p);
}
}  // namespace

TEST(Reoriented, EveryProperOrientationKeepsTheCells) {
  StructuredBlock b = wavy();
  b.iblank()(1, 2, 0) = iblank_hole;
  b.iblank()(-1, 0, 2) = iblank_fringe;  // a ghost cell
  const BlockMetrics mb = compute_metrics(b);
  for (const IndexTransform& t : proper_orientations()) {
    const StructuredBlock r = reoriented(b, t);
    const IndexTransform m = anchored(t, b.cells());
    for (int d = 0; d < 3; ++d) EXPECT_EQ(r.cells()[t.axis[d]], b.cells()[d]);
    EXPECT_EQ(r.name(), b.name());
    // The vertex box maps onto the new one.
    EXPECT_EQ(m.vertex({0, 0, 0})[0] >= 0, true);
    for_each_index(b.vertex_box(), [&](int i, int j, int k) {
      const auto v = m.vertex({i, j, k});
      ASSERT_TRUE(r.vertex_box().contains(v[0], v[1], v[2]));
      EXPECT_EQ(r.vertex(v[0], v[1], v[2]).x, b.vertex(i, j, k).x);
      EXPECT_EQ(r.vertex(v[0], v[1], v[2]).z, b.vertex(i, j, k).z);
    });
    // Still right-handed: the same cells with the same volumes (to round-off: other corner order).
    const BlockMetrics mr = checked_metrics(r);
    for_each_index(b.cell_box(), [&](int i, int j, int k) {
      const auto c = m.cell({i, j, k});
      EXPECT_NEAR(mr.volume(c[0], c[1], c[2]), mb.volume(i, j, k), 1e-15);
    });
    const auto h = m.cell({1, 2, 0});
    EXPECT_EQ(r.iblank()(h[0], h[1], h[2]), iblank_hole);
    const auto g = m.cell({-1, 0, 2});
    EXPECT_EQ(r.iblank()(g[0], g[1], g[2]), iblank_fringe);
    // Turning back gives the block bit for bit, ghost vertices included (extrapolated from the same
    // interior).
    const StructuredBlock back = reoriented(r, t.inverse());
    ASSERT_EQ(back.cells(), b.cells());
    for_each_index(b.vertices().layout().with_ghosts(), [&](int i, int j, int k) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back.vertices()(i, j, k, c), b.vertices()(i, j, k, c));
    });
  }
  EXPECT_THROW(reoriented(b, IndexTransform{{0, 1, 2}, {1, 1, -1}, {}}), std::invalid_argument);
}

TEST(ExtractCells, APieceHasTheParentsGeometryGhostsIncluded) {
  StructuredBlock parent = wavy();
  parent.iblank()(4, 3, 2) = iblank_hole;
  const BlockMetrics mp = compute_metrics(parent);
  for (const IndexBox& box : {IndexBox{{0, 0, 0}, {5, 4, 3}}, IndexBox{{2, 1, 0}, {5, 3, 2}},
                              IndexBox{{1, 1, 1}, {2, 2, 2}}, IndexBox{{0, 2, 1}, {3, 4, 3}}}) {
    const StructuredBlock p = extract_cells(parent, box, "piece", 7);
    EXPECT_EQ(p.name(), "piece");
    EXPECT_EQ(p.index(), 7);
    EXPECT_EQ(p.source(), parent.source());
    EXPECT_EQ(p.cells(), (std::array<int, 3>{box.size(0), box.size(1), box.size(2)}));
    const auto& o = box.lo;
    for_each_index(p.vertices().layout().with_ghosts(), [&](int i, int j, int k) {
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(p.vertices()(i, j, k, c), parent.vertices()(i + o[0], j + o[1], k + o[2], c));
    });
    // Every cell of the piece, ghost cells too, has the parent's volume bit for bit.
    const BlockMetrics m = compute_metrics(p);
    for_each_index(m.volume.layout().with_ghosts(), [&](int i, int j, int k) {
      EXPECT_EQ(m.volume(i, j, k), mp.volume(i + o[0], j + o[1], k + o[2]));
      EXPECT_EQ(p.iblank()(i, j, k), parent.iblank()(i + o[0], j + o[1], k + o[2]));
    });
  }
  EXPECT_THROW(extract_cells(parent, {{0, 0, 0}, {6, 4, 3}}, "x", 0), std::invalid_argument);
  EXPECT_THROW(extract_cells(parent, {{-1, 0, 0}, {2, 4, 3}}, "x", 0), std::invalid_argument);
  EXPECT_THROW(extract_cells(parent, {{2, 0, 0}, {2, 4, 3}}, "x", 0), std::invalid_argument);
}
