// Block-to-block halos: every ghost over an interface holds the value of the original cell (vertex) it
// stands for, through turned pieces and through pieces thinner than the halo; periodic self-interfaces
// fill what the old periodic condition filled; chains that end on a physical boundary are refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "flow/gas.hpp"
#include "flow/solver.hpp"
#include "grid/generators.hpp"
#include "grid/metrics.hpp"
#include "multiblock_test_grids.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;
const std::array<BcKind, 6> walls{BcKind::tangent_wall, BcKind::tangent_wall, BcKind::tangent_wall,
                                  BcKind::tangent_wall, BcKind::tangent_wall, BcKind::tangent_wall};

// A value per original cell that tells every cell apart.
Vec5 tag(const std::array<int, 3>& o) {
  return {double(o[0]), double(o[1]), double(o[2]), 100.0 * o[0] + o[1], 1.0};
}

grid::StructuredBlock box(std::array<int, 3> n) {
  grid::WavyBoxParams p;
  p.cells = n;
  return grid::make_wavy_box(p);
}

std::vector<ArrayView<double>> w_views(std::vector<FlowBlock>& blocks) {
  std::vector<ArrayView<double>> v;
  for (FlowBlock& fb : blocks) v.push_back(fb.w.view());
  return v;
}

// Fills the pieces' interiors with the tags of their original cells, exchanges, and checks every
// interface ghost (both layers) against the tag of the original cell it stands for.
void expect_ghosts_are_the_original_cells(const testing::CutCase& c) {
  testing::LocalRun run = testing::set_up(c, testing::one_rank(c), freestream_primitive(0.5, 0, 0, gam), gam);
  for (std::size_t b = 0; b < run.blocks.size(); ++b)
    for_each_index(run.blocks[b].grid.cell_box(), [&](int i, int j, int k) {
      put5(run.blocks[b].w, i, j, k, tag(c.to_orig[b].cell({i, j, k})));
    });
  run.halos.exchange(w_views(run.blocks), halo_tag_w);
  std::size_t checked = 0;
  for (const grid::BlockInterface& f : c.interfaces) {
    const int d = grid::side_dir(f.side);
    const bool high = grid::side_is_high(f.side);
    IndexBox g = f.cells;
    g.lo[d] = high ? c.cells[std::size_t(f.block)][d] : -2;
    g.hi[d] = g.lo[d] + 2;
    for_each_index(g, [&](int i, int j, int k) {
      const Vec5 want = tag(c.to_orig[std::size_t(f.block)].cell({i, j, k}));
      const Vec5 got = get5(run.blocks[std::size_t(f.block)].w, i, j, k);
      for (int m = 0; m < 5; ++m)
        ASSERT_EQ(got[m], want[m]) << "block " << f.block << " ghost " << i << "," << j << "," << k;
      ++checked;
    });
  }
  EXPECT_GT(checked, 0u);
  EXPECT_EQ(run.halos.plan().ghosts(), checked);
}

TEST(HaloPlan, GhostsOfTurnedPiecesHoldTheOriginalCells) {
  using testing::Piece;
  // 2 x 2 pieces in i and j, one turned a quarter about k, one flipped, one turned about i (k against j).
  std::vector<Piece> p = {
      {{{0, 0, 0}, {5, 4, 3}}}, {{{5, 0, 0}, {9, 4, 3}}}, {{{0, 4, 0}, {5, 7, 3}}}, {{{5, 4, 0}, {9, 7, 3}}}};
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  p[2].sign = {-1, -1, 1};
  p[3].axis = {0, 2, 1};
  p[3].sign = {1, 1, -1};
  expect_ghosts_are_the_original_cells(testing::cut(box({9, 7, 3}), p, walls));
}

TEST(HaloPlan, ASecondGhostLayerBeyondAOneCellPieceChainsToTheNextPiece) {
  using testing::Piece;
  std::vector<Piece> p = {{{{0, 0, 0}, {4, 3, 2}}}, {{{4, 0, 0}, {5, 3, 2}}}, {{{5, 0, 0}, {9, 3, 2}}}};
  p[1].axis = {1, 0, 2};  // the thin piece turned too: the chain leaves it through its j face
  p[1].sign = {-1, 1, 1};
  expect_ghosts_are_the_original_cells(testing::cut(box({9, 3, 2}), p, walls));
}

TEST(HaloPlan, AChainEndingOnAPhysicalBoundaryIsRefusedNamingTheBlocks) {
  using testing::Piece;
  const testing::CutCase c =
      testing::cut(box({9, 3, 2}), {{{{0, 0, 0}, {1, 3, 2}}}, {{{1, 0, 0}, {9, 3, 2}}}}, walls);
  try {
    build_halo_plan(HaloKind::cells, c.cells, c.interfaces, testing::one_rank(c));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ghost cell (-1, 1, 1) of block 2 lies in block 1 at cell (0, 1, 1)"), std::string::npos)
        << m;
    EXPECT_NE(m.find("a physical boundary"), std::string::npos) << m;
  }
}

TEST(HaloPlan, AnUnknownBlockOrAMirrorTransformIsRefused) {
  const std::array<int, 3> cells[1] = {{4, 4, 4}};
  const parallel::BlockDistribution d = parallel::distribute_blocks(std::vector<std::int64_t>{64}, 1, 0);
  std::vector<grid::BlockInterface> f = periodic_interfaces(0, cells[0], 0, {1, 0, 0});
  f[0].donor = 3;
  EXPECT_THROW(build_halo_plan(HaloKind::cells, cells, f, d), std::invalid_argument);
  f[0].donor = 0;
  f[0].to_donor.sign = {1, 1, -1};
  EXPECT_THROW(build_halo_plan(HaloKind::cells, cells, f, d), std::invalid_argument);
}

// Ghost vertices over interfaces are the neighbours' vertices: ghost cells have the original's volumes
// and centroids (an extrapolated ghost on this wavy grid differs by O(amplitude h)).
TEST(HaloPlan, GhostVerticesMakeTheOriginalGhostCellGeometry) {
  using testing::Piece;
  const grid::StructuredBlock g = box({9, 7, 3});
  std::vector<Piece> p = {{{{0, 0, 0}, {5, 7, 3}}}, {{{5, 0, 0}, {9, 7, 3}}}};
  p[1].axis = {1, 0, 2};
  p[1].sign = {1, -1, 1};
  const testing::CutCase c = testing::cut(g, p, walls);
  const testing::LocalRun run =
      testing::set_up(c, testing::one_rank(c), freestream_primitive(0.5, 0, 0, gam), gam);
  const grid::BlockMetrics orig = grid::compute_metrics(g);
  for (const grid::BlockInterface& f : c.interfaces) {
    const FlowBlock& fb = run.blocks[std::size_t(f.block)];
    const int d = grid::side_dir(f.side);
    const bool high = grid::side_is_high(f.side);
    IndexBox gb = f.cells;
    gb.lo[d] = high ? fb.cells()[d] : -2;
    gb.hi[d] = gb.lo[d] + 2;
    for_each_index(gb, [&](int i, int j, int k) {
      const auto o = c.to_orig[std::size_t(f.block)].cell({i, j, k});
      EXPECT_NEAR(fb.metrics.volume(i, j, k), orig.volume(o[0], o[1], o[2]),
                  1e-14 * orig.volume(o[0], o[1], o[2]));
      const Vec3 a = fb.metrics.centroid(i, j, k), b = orig.centroid(o[0], o[1], o[2]);
      EXPECT_LT(norm(a - b), 1e-14);
    });
    EXPECT_EQ(fb.vertices0.storage(), fb.grid.vertices().storage());
  }
}

// The old periodic condition copied the cell one period away (p = g -+ n along the direction); the
// self-interfaces fill exactly that, also across a direction one cell wide (its second layer chains).
TEST(Periodic, SelfInterfacesFillWhatThePeriodicConditionFilled) {
  const std::array<int, 3> n{6, 1, 4};
  const std::array<int, 3> cells[1] = {n};
  std::vector<grid::BlockInterface> faces;
  for (int d : {0, 1})
    for (const grid::BlockInterface& f :
         periodic_interfaces(0, n, d, {d == 0 ? 1.0 : 0.0, d == 1 ? 1.0 : 0.0, 0}))
      faces.push_back(f);
  BlockHalos halos(build_halo_plan(HaloKind::cells, cells, faces,
                                   parallel::distribute_blocks(std::vector<std::int64_t>{24}, 1, 0)));
  std::vector<FlowBlock> blocks(1);
  blocks[0].grid = box(n);
  blocks[0].boundaries = {{BcKind::symmetry, Side::kmin, {{0, 0, 0}, n}},
                          {BcKind::symmetry, Side::kmax, {{0, 0, 0}, n}}};
  initialise_block(blocks[0], freestream_primitive(0.5, 0, 0, gam), gam);
  for_each_index(blocks[0].grid.cell_box(), [&](int i, int j, int k) {
    put5(blocks[0].w, i, j, k, tag({i, j, k}));
  });
  halos.exchange(w_views(blocks), halo_tag_w);
  auto wrap = [](int a, int m) { return ((a % m) + m) % m; };
  for (int d : {0, 1})
    for (int layer : {-2, -1, 0, 1})
      for_each_index(blocks[0].grid.cell_box(), [&](int i, int j, int k) {
        std::array<int, 3> gh{i, j, k};
        gh[d] = layer < 0 ? layer : n[d] + layer;
        std::array<int, 3> src = gh;
        src[d] = wrap(gh[d], n[d]);
        for (int c = 0; c < 5; ++c)
          ASSERT_EQ(blocks[0].w(gh[0], gh[1], gh[2], c), blocks[0].w(src[0], src[1], src[2], c));
      });
}

TEST(Periodic, IsNoLongerAConditionOfTheFlowSolver) {
  std::vector<FlowBlock> blocks(1);
  const std::array<int, 3> n{3, 3, 3};
  blocks[0].grid = box(n);
  blocks[0].boundaries = {{BcKind::periodic, Side::imin, {{0, 0, 0}, n}}};
  initialise_block(blocks[0], freestream_primitive(0.5, 0, 0, gam), gam);
  EXPECT_THROW(apply_boundaries(blocks[0], freestream_primitive(0.5, 0, 0, gam), gam), std::logic_error);
}

}  // namespace
}  // namespace freeflight::flow
