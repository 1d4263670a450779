// The overset grids of a flow case (coupling/overset_setup.hpp): superblocks from the interfaces, the
// face patches and hierarchy from the deck, and true ghost vertices across block-to-block interfaces.

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/error.hpp"
#include "coupling/flow_connectivity.hpp"
#include "coupling/flow_grids.hpp"
#include "coupling/overset_setup.hpp"
#include "grid/block_split.hpp"
#include "grid/plot3d.hpp"
#include "test_files.hpp"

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

// A closing surface: each block of the file a sheet (one vertex layer along one direction), scaled to flow
// units, given to the superblock of its deck block; a block that is no sheet is refused naming the file.
TEST(OversetGrids, ClosingSurfacesAreReadScaledAndGivenTheirSuperblock) {
  FlowConfig cfg = three_blocks();
  cfg.grid_scale = 0.5;
  const Pieces p = pieces_of(cfg);
  const std::vector<int> sb = superblocks_of(p.pieces.size(), p.interfaces);
  const std::filesystem::path dir = test::scratch_dir("overset_setup_", "closing");
  grid::Plot3dGridBlock sheet;  // 3 x 1 x 2 vertices in the plane y = 4 (grid units)
  sheet.dims = {3, 1, 2};
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) {
      sheet.x.push_back(10.0 + i);
      sheet.y.push_back(4.0);
      sheet.z.push_back(2.0 * k);
    }
  grid::write_plot3d(dir / "root.xyz", std::span(&sheet, 1), grid::Plot3dFormat{});
  cfg.overset.closing_surfaces = {{2, dir / "root.xyz", "deck.toml:42"}};
  const std::vector<overset::ClosingSurface> c = read_closing_surfaces(cfg, p.pieces, sb);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].superblock, 1);                 // the store's
  EXPECT_EQ(c[0].surface.triangles.size(), 4u);  // 2 x 1 quads, two triangles each
  ASSERT_FALSE(c[0].surface.points.empty());
  for (const Vec3& x : c[0].surface.points) EXPECT_EQ(x.y, 2.0);  // 4 grid units at scale 0.5

  grid::Plot3dGridBlock solid = sheet;  // 3 x 2 x 1 would be a sheet too; 3 x 1 x 2 -> 3 x 2 x 2 is not
  solid.dims = {3, 2, 2};
  for (std::size_t n = 0, m = solid.x.size(); n < m; ++n) {
    solid.x.push_back(solid.x[n]);
    solid.y.push_back(5.0);
    solid.z.push_back(solid.z[n]);
  }
  grid::write_plot3d(dir / "solid.xyz", std::span(&solid, 1), grid::Plot3dFormat{});
  cfg.overset.closing_surfaces = {{0, dir / "solid.xyz", "deck.toml:43"}};
  try {
    read_closing_surfaces(cfg, p.pieces, sb);
    ADD_FAILURE() << "a block that is no sheet was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("solid.xyz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("deck.toml:43"), std::string::npos) << e.what();
  }
  cfg.overset.closing_surfaces = {{0, dir / "missing.xyz", "deck.toml:44"}};
  EXPECT_THROW(read_closing_surfaces(cfg, p.pieces, sb), InputError);
}

// The whole setup: the Assembler built from the deck-like case assembles it (the store, apart from the
// others, overlaps nothing: no receivers; the wing's overset face has no donor grid: orphans).
TEST(OversetAssemblerSetup, BuildsAndAssemblesTheCase) {
  const FlowConfig cfg = three_blocks();
  const Pieces p = pieces_of(cfg);
  overset::Assembler a = make_overset_assembler(cfg, p.grids, p.pieces, p.interfaces, p.names);
  ASSERT_EQ(a.grids().size(), 4u);
  EXPECT_EQ(a.grids()[3].body, 0);
  const std::vector<RigidTransform> poses(4);
  const overset::Assembly& r = a.assemble(poses);
  ASSERT_EQ(r.iblank.size(), 4u);
  for (const overset::Receiver& x : r.receivers) EXPECT_LT(x.grid, 2) << "only the wing's pieces receive";
  EXPECT_GT(r.stats.orphans, 0);
}

}  // namespace
}  // namespace freeflight::coupling
