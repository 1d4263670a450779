// The overset grids of a flow case (coupling/overset_setup.hpp): superblocks from the interfaces, the
// face patches and hierarchy from the deck, and true ghost vertices across block-to-block interfaces.

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "coupling/flow_connectivity.hpp"
#include "coupling/flow_grids.hpp"
#include "coupling/overset_setup.hpp"
#include "grid/block_split.hpp"

namespace freeflight::coupling {
namespace {

grid::BlockInterface join(int a, int b) {
  grid::BlockInterface f;
  f.block = a;
  f.donor = b;
  return f;
}

TEST(SuperblocksOf, ChainsJoinAndAreNumberedByTheirFirstPiece) {
  // 0-1-2 joined in a chain given out of order, 3 alone, 4-5 joined (both directions, as receiver
  // entries come in pairs).
  const std::vector<grid::BlockInterface> f = {join(2, 1), join(5, 4), join(4, 5), join(0, 1)};
  EXPECT_EQ(superblocks_of(6, f), (std::vector<int>{0, 0, 0, 1, 2, 2}));
  // A later piece joining two earlier chains merges them under the first piece's number.
  const std::vector<grid::BlockInterface> g = {join(1, 3), join(0, 2), join(2, 3)};
  EXPECT_EQ(superblocks_of(4, g), (std::vector<int>{0, 0, 0, 0}));
}

TEST(SuperblocksOf, PeriodicSelfInterfaceLeavesAPieceOnItsOwn) {
  const std::vector<grid::BlockInterface> f = {join(1, 1), join(1, 1), join(2, 0)};
  EXPECT_EQ(superblocks_of(4, f), (std::vector<int>{0, 1, 0, 2}));
  EXPECT_EQ(superblocks_of(3, {}), (std::vector<int>{0, 1, 2}));
  EXPECT_THROW(superblocks_of(2, std::vector<grid::BlockInterface>{join(0, 2)}), std::invalid_argument);
}

flow::BoundaryRegion face(flow::BcKind kind, flow::Side side, const std::array<int, 3>& cells) {
  return {kind, side, IndexBox{{0, 0, 0}, cells}, -1};
}

// Three deck blocks: "wing" (8 x 3 x 2 cells on the unit cube: a wall at imin, an overset face at jmin,
// split in two pieces along i) joined at x = 1 to "tail" (2 x 3 x 2 cells on [1, 2]: coarser along i, so
// an extrapolated ghost would differ from its true vertex), and "store" apart at x = 5, in a body.
FlowConfig three_blocks() {
  FlowConfig cfg;
  auto block = [&](const std::string& name, double x0, double x1, std::array<int, 3> n) {
    FlowBlockConfig b;
    b.source = BlockSource::box;
    b.box.lo = {x0, 0.0, 0.0};
    b.box.hi = {x1, 1.0, 1.0};
    b.box.cells = n;
    b.box.name = name;
    b.box.index = int(cfg.blocks.size());
    cfg.blocks.push_back(b);
  };
  using flow::BcKind;
  using flow::Side;
  block("wing", 0.0, 1.0, {8, 3, 2});
  cfg.blocks[0].boundaries = {
      face(BcKind::tangent_wall, Side::imin, {8, 3, 2}), face(BcKind::overset, Side::jmin, {8, 3, 2}),
      face(BcKind::farfield, Side::jmax, {8, 3, 2}), face(BcKind::symmetry, Side::kmin, {8, 3, 2}),
      face(BcKind::symmetry, Side::kmax, {8, 3, 2})};
  block("tail", 1.0, 2.0, {2, 3, 2});
  for (Side s : {Side::imax, Side::jmin, Side::jmax, Side::kmin, Side::kmax})
    cfg.blocks[1].boundaries.push_back(face(BcKind::farfield, s, {2, 3, 2}));
  block("store", 5.0, 6.0, {2, 2, 2});
  for (Side s : {Side::imin, Side::imax, Side::jmin, Side::jmax, Side::kmin, Side::kmax})
    cfg.blocks[2].boundaries.push_back(face(BcKind::farfield, s, {2, 2, 2}));
  cfg.connectivity.max_piece_cells = 24;  // splits the wing (48 cells) once, at i = 4
  FlowBodyConfig body;
  body.name = "store";
  body.blocks = {2};
  cfg.bodies.push_back(body);
  cfg.overset.enabled = true;
  cfg.overset.priority = {0, 0, 3};
  cfg.overset.body_group = {0};
  cfg.overset.group_names = {"stores"};
  return cfg;
}

struct Pieces {
  std::vector<grid::StructuredBlock> grids;
  std::vector<grid::BlockPiece> pieces;
  std::vector<grid::BlockInterface> interfaces;
  std::vector<std::string> names;
};

Pieces pieces_of(const FlowConfig& cfg) {
  Pieces p;
  p.grids = make_grids(cfg);
  const std::vector<grid::BlockInterface> joins = connect_blocks(cfg, p.grids);
  std::vector<std::array<int, 3>> cells;
  for (const grid::StructuredBlock& g : p.grids) cells.push_back(g.cells());
  p.pieces = grid::split_blocks(cells, cfg.connectivity.max_piece_cells);
  p.interfaces = grid::piece_interfaces(p.pieces, cells, joins);
  for (std::size_t i = 0; i < p.pieces.size(); ++i) p.names.push_back(fmt::format("piece{}", i));
  return p;
}

TEST(OversetGrids, PatchesAndHierarchyComeFromTheDeck) {
  const FlowConfig cfg = three_blocks();
  const Pieces p = pieces_of(cfg);
  ASSERT_EQ(p.pieces.size(), 4u);  // wing/1, wing/2, tail, store
  const std::vector<overset::OversetGrid> g =
      make_overset_grids(cfg, p.grids, p.pieces, p.interfaces, p.names);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].name, "piece0");
  EXPECT_EQ((std::vector<int>{g[0].superblock, g[1].superblock, g[2].superblock, g[3].superblock}),
            (std::vector<int>{0, 0, 0, 1}));
  EXPECT_EQ(g[0].body, -1);
  EXPECT_EQ(g[3].body, 0);
  EXPECT_EQ(g[0].group, -1);
  EXPECT_EQ(g[3].group, 0);
  EXPECT_EQ(g[0].priority, 0);
  EXPECT_EQ(g[3].priority, 3);
  // The wall is on the first piece only (the second piece's imin is the cut); the overset face on both.
  ASSERT_EQ(g[0].walls.size(), 1u);
  EXPECT_EQ(g[0].walls[0].side, grid::Side::imin);
  EXPECT_TRUE(g[1].walls.empty());
  ASSERT_EQ(g[1].overlap.size(), 1u);
  EXPECT_EQ(g[1].overlap[0].side, grid::Side::jmin);
  EXPECT_EQ(g[1].overlap[0].cells.size(0), 4);  // the piece's 4 cells along i, in its own indices
  EXPECT_EQ(g[0].physical.size(), 3u);          // jmax, kmin, kmax
  EXPECT_TRUE(g[2].walls.empty() && g[2].overlap.empty());
  EXPECT_EQ(g[2].physical.size(), 5u);
  // Metrics of the reference geometry: a wing cell is 1/8 x 1/3 x 1/2.
  EXPECT_NEAR(g[0].metrics0.volume(0, 0, 0), 1.0 / 48.0, 1e-15);
}

TEST(OversetGrids, GhostVerticesAreTheNeighboursTrueVertices) {
  const FlowConfig cfg = three_blocks();
  const Pieces p = pieces_of(cfg);
  const std::vector<overset::OversetGrid> g =
      make_overset_grids(cfg, p.grids, p.pieces, p.interfaces, p.names);
  // The second wing piece (i vertices 0..4 at x = 0.5 .. 1) reaches over x = 1 into the tail, whose
  // spacing along i is 0.5: its ghost vertices i = 5, 6 are the tail's vertices 1, 2 (x = 1.5, 2), not the
  // wing's spacing extrapolated (1.125, 1.25). The copies are exact.
  const grid::StructuredBlock& wing2 = g[1].block0;
  const grid::StructuredBlock& tail = p.grids[1];
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 3; ++j)
      for (int l = 1; l <= 2; ++l) {
        const Vec3 ghost = wing2.vertex(4 + l, j, k), real = tail.vertex(l, j, k);
        EXPECT_EQ(ghost.x, real.x) << j << " " << k << " " << l;
        EXPECT_EQ(ghost.y, real.y);
        EXPECT_EQ(ghost.z, real.z);
      }
  EXPECT_EQ(wing2.vertex(6, 0, 0).x, 2.0);
  // And the tail's ghosts are the wing's vertices: x = 1 - 1/8, 1 - 2/8.
  EXPECT_DOUBLE_EQ(g[2].block0.vertex(-1, 1, 1).x, 0.875);
  EXPECT_DOUBLE_EQ(g[2].block0.vertex(-2, 1, 1).x, 0.75);
  // The cell metrics see them: the ghost cell beyond the wing piece's imax has the tail's volume.
  EXPECT_NEAR(g[1].metrics0.volume(4, 0, 0), 0.5 / 6.0, 1e-15);
}

}  // namespace
}  // namespace freeflight::coupling
