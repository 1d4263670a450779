// The many-block keys of a flow deck: [[interface]], [connectivity], [partition], [numerics] smoother,
// the body-fitted generators' keys, and the coverage of faces by conditions and interfaces together.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "case/case.hpp"
#include "case/deck_table.hpp"
#include "case/flow_deck.hpp"
#include "case/interface_deck.hpp"

using namespace freeflight;
using namespace freeflight::deck;

namespace {

coupling::FlowConfig parse(const std::string& text) {
  const auto d = Deck::parse(text, "f.toml");
  d->root().table("case").string("type");  // read by load_case before the flow sections
  return parse_flow_case(d->root());
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Two boxes of 4 x 4 x 1 cells side by side in x: "left" [0, 1] and "right" [x0, x0 + 1] (x0 = 1: they
// touch, so left's imax meets right's imin), far field on every other face, symmetry in k; `rest` appended.
std::string two_boxes(std::string_view rest, double x0 = 1.0) {
  return fmt::format(R"([case]
type = "flow"
[freestream]
mach = 0.5
[[block]]
name = "left"
generator = "box"
hi = [1, 1, 0.1]
cells = [4, 4, 1]
  [[block.boundary]]
  kind = "farfield"
  face = "imin"
  [[block.boundary]]
  kind = "farfield"
  face = "jmin"
  [[block.boundary]]
  kind = "farfield"
  face = "jmax"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmin"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmax"
[[block]]
name = "right"
generator = "box"
lo = [{}, 0, 0]
hi = [{}, 1, 0.1]
cells = [4, 4, 1]
  [[block.boundary]]
  kind = "farfield"
  face = "imax"
  [[block.boundary]]
  kind = "farfield"
  face = "jmin"
  [[block.boundary]]
  kind = "farfield"
  face = "jmax"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmin"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmax"
[time]
steps = 2
{}
)",
                     x0, x0 + 1.0, rest);
}

}  // namespace

TEST(InterfaceDeck, DefaultsJoinTouchingFacesAutomaticallyAndNeverSplit) {
  const coupling::FlowConfig c = parse(two_boxes(""));
  EXPECT_TRUE(c.connectivity.automatic);
  EXPECT_EQ(c.connectivity.tolerance, 1e-6);
  EXPECT_EQ(c.connectivity.max_piece_cells, 0);
  EXPECT_TRUE(c.connectivity.interfaces.empty());
  EXPECT_EQ(c.numerics.smoother, flow::Smoother::lexicographic);
}

TEST(InterfaceDeck, FacesThatDoNotTouchAreLeftOpenAndNamed) {
  // A gap of 0.5 between the boxes: nothing coincides with left's imax.
  EXPECT_EQ(error_of(two_boxes("", 1.5)),
            "f.toml:10:3: block[1].boundary: block 1 'left' face imax (i = 4): cells j 1..4, k 1..1 have no "
            "boundary condition or interface, and no other block face coincides with them for automatic "
            "connection");
}

TEST(InterfaceDeck, AGapBelowTheToleranceStillJoins) {
  // 1e-8 of a 0.25 cell is below 1e-6 of it; 1e-4 of it is not.
  EXPECT_EQ(error_of(two_boxes("", 1.0 + 0.25e-8)), "");
  EXPECT_NE(error_of(two_boxes("", 1.0 + 0.25e-4)), "");
  EXPECT_EQ(error_of(two_boxes("[connectivity]\ntolerance = 1e-3\n", 1.0 + 0.25e-4)), "");
}

TEST(InterfaceDeck, AnInterfaceByNameOrNumberFillsTheConfig) {
  const coupling::FlowConfig c = parse(two_boxes(R"d([connectivity]
automatic = false
[partition]
max_piece_cells = 8
[numerics]
smoother = "lexicographic"
[[interface]]
blocks = [1, "right"]
faces = ["imax", "imin"]
ranges = ["(4,1,1) (4,*,1)", "(1,1,1) (1,4,1)"]
transform = [1, 2, 3]
)d"));
  EXPECT_FALSE(c.connectivity.automatic);
  EXPECT_EQ(c.connectivity.max_piece_cells, 8);
  ASSERT_EQ(c.connectivity.interfaces.size(), 1u);
  const coupling::InterfaceConfig& f = c.connectivity.interfaces[0];
  EXPECT_EQ(f.block_a, 0);
  EXPECT_EQ(f.block_b, 1);
  EXPECT_EQ(f.side_a, flow::Side::imax);
  EXPECT_EQ(f.side_b, flow::Side::imin);
  EXPECT_EQ(f.cells_a, (IndexBox{{3, 0, 0}, {4, 4, 1}}));
  EXPECT_EQ(f.cells_b, (IndexBox{{0, 0, 0}, {1, 4, 1}}));
  EXPECT_EQ(f.transform, (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(f.origin, "f.toml:54");  // the [[interface]] line
}

TEST(InterfaceDeck, WithoutAutomaticConnectionAnInterfaceMustCoverTheFace) {
  const std::string rest = "[connectivity]\nautomatic = false\n";
  EXPECT_NE(error_of(two_boxes(rest))
                .find("have no boundary condition or interface ([connectivity] automatic = "
                      "false)"),
            std::string::npos);
  // Half the face joined: the other half is named.
  EXPECT_EQ(error_of(two_boxes(rest + R"d([[interface]]
blocks = ["left", "right"]
faces = ["imax", "imin"]
ranges = ["(4,1,1) (4,2,1)", "(1,1,1) (1,2,1)"]
)d")),
            "f.toml:10:3: block[1].boundary: block 1 'left' face imax (i = 4): cells j 3..4, k 1..1 have no "
            "boundary condition or interface ([connectivity] automatic = false)");
}

TEST(InterfaceDeck, TwoInterfacesOnOneFaceAreNamedBoth) {
  const std::string e = error_of(two_boxes(R"([[interface]]
blocks = ["left", "right"]
faces = ["imax", "imin"]
[[interface]]
blocks = ["right", "left"]
faces = ["imin", "imax"]
)"));
  EXPECT_EQ(
      e,
      "f.toml:53:9: interface[2].faces: block 1 'left' face imax (i = 4): cells j 1..4, k 1..1 are covered "
      "twice: by the interface of f.toml:48 and the interface of f.toml:51");
}

TEST(InterfaceDeck, PatchSizesMustAgreeUnderTheTransform) {
  // A transform that swaps j and k meets a 4 x 1 patch with a 1 x 4 one.
  EXPECT_NE(
      error_of(two_boxes(R"([[interface]]
blocks = ["left", "right"]
faces = ["imax", "imin"]
transform = [1, 3, -2]
)"))
          .find("interface[1].faces: the patches differ in size under transform [ 1, 3, -2 ]: block 1 'left' "
                "face imax has 4 x 1 cells (j x k), block 2 'right' face imin has 4 x 1 cells (j x k) (the "
                "first's j runs along the second's k)"),
      std::string::npos);
}

TEST(InterfaceDeck, ExactlyTheTwentyFourProperOrientationsAreAccepted) {
  int accepted = 0;
  const int perms[6][3] = {{1, 2, 3}, {1, 3, 2}, {2, 1, 3}, {2, 3, 1}, {3, 1, 2}, {3, 2, 1}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      const std::array<int, 3> t{(signs & 1 ? -1 : 1) * p[0], (signs & 2 ? -1 : 1) * p[1],
                                 (signs & 4 ? -1 : 1) * p[2]};
      const auto d = Deck::parse(fmt::format("transform = [{}, {}, {}]", t[0], t[1], t[2]), "t.toml");
      try {
        const grid::IndexTransform tr = parse_transform(d->root(), "transform");
        EXPECT_TRUE(tr.proper());
        for (int e = 0; e < 3; ++e) EXPECT_EQ(tr.cgns_code(e), t[std::size_t(e)]);
        ++accepted;
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("determinant -1"), std::string::npos) << e.what();
      }
    }
  EXPECT_EQ(accepted, 24);
  const auto d = Deck::parse("transform = [1, 1, 3]", "t.toml");
  EXPECT_THROW(parse_transform(d->root(), "transform"), InputError);
}

TEST(InterfaceDeck, PeriodicPairsOnOppositeFacesAreAccepted) {
  std::string deck = two_boxes("[connectivity]\nautomatic = false\n");
  // Both boxes periodic in k instead of symmetric, and joined by a deck interface.
  std::size_t at = 0;
  while ((at = deck.find("symmetry", at)) != std::string::npos) deck.replace(at, 8, "periodic");
  deck += "[[interface]]\nblocks = [\"left\", \"right\"]\nfaces = [\"imax\", \"imin\"]\n";
  EXPECT_EQ(error_of(deck), "");
}

TEST(InterfaceDeck, AnOGridOfFourBlocksIsRead) {
  std::string deck = "[case]\ntype = \"flow\"\n[freestream]\nmach = 0.3\n";
  for (int b = 1; b <= 4; ++b)
    deck += fmt::format(R"([[block]]
generator = "cylinder_ogrid"
radius = 0.5
outer_radius = 20
span = 0.1
cells = [64, 32, 1]
blocks = 4
block = {}
wall_spacing = 0.005
  [[block.boundary]]
  kind = "tangent_wall"
  face = "jmin"
  [[block.boundary]]
  kind = "farfield"
  face = "jmax"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmin"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmax"
)",
                        b);
  deck += "[time]\nsteps = 2\n";
  const coupling::FlowConfig c = parse(deck);
  ASSERT_EQ(c.blocks.size(), 4u);
  for (int b = 0; b < 4; ++b) {
    const coupling::FlowBlockConfig& bc = c.blocks[std::size_t(b)];
    EXPECT_EQ(bc.source, coupling::BlockSource::cylinder_ogrid);
    EXPECT_EQ(bc.cylinder.block, b);
    EXPECT_EQ(bc.cylinder.blocks, 4);
    EXPECT_EQ(bc.cylinder.cells, (std::array<int, 3>{64, 32, 1}));
    EXPECT_EQ(bc.cylinder.outer_radius, 20.0);
    EXPECT_EQ(bc.cylinder.wall_spacing, 0.005);
    EXPECT_EQ(bc.cylinder.index, b);
    // The whole faces are those of this block's 16 x 32 x 1 cells.
    EXPECT_EQ(bc.boundaries[0].cells, (IndexBox{{0, 0, 0}, {16, 32, 1}}));
  }
}

TEST(InterfaceDeck, ASphereIsRead) {
  const coupling::FlowConfig c = parse(R"([case]
type = "flow"
[freestream]
mach = 0.3
[[block]]
generator = "sphere"
radius = 0.5
outer_radius = 5
cells = [8, 12, 16]
  [[block.boundary]]
  kind = "tangent_wall"
  face = "imin"
  [[block.boundary]]
  kind = "farfield"
  face = "imax"
  [[block.boundary]]
  kind = "polar_axis"
  face = "jmin"
  [[block.boundary]]
  kind = "polar_axis"
  face = "jmax"
[time]
steps = 2
)");
  ASSERT_EQ(c.blocks.size(), 1u);
  EXPECT_EQ(c.blocks[0].source, coupling::BlockSource::sphere);
  EXPECT_EQ(c.blocks[0].sphere.cells, (std::array<int, 3>{8, 12, 16}));
  EXPECT_EQ(c.blocks[0].sphere.outer_radius, 5.0);
  EXPECT_EQ(c.blocks[0].boundaries[2].kind, flow::BcKind::polar_axis);
}

TEST(InterfaceDeck, TheCylinderExampleIsAValidDeck) {
  // examples/cylinder: the deck side of `freeflight check` (its grids need the cylinder generator).
  const Case k =
      load_case(std::filesystem::path(FREEFLIGHT_SOURCE_DIR) / "examples" / "cylinder" / "cylinder.toml");
  ASSERT_TRUE(k.flow);
  const coupling::FlowConfig& c = *k.flow;
  ASSERT_EQ(c.blocks.size(), 4u);
  int cells = 0;
  for (std::size_t b = 0; b < 4; ++b) {
    EXPECT_EQ(c.blocks[b].cylinder.block, int(b));
    cells += c.blocks[b].cylinder.cells[0] / c.blocks[b].cylinder.blocks * c.blocks[b].cylinder.cells[1];
  }
  EXPECT_EQ(cells, 64 * 32);
  EXPECT_TRUE(c.connectivity.automatic);
  EXPECT_EQ(c.freestream.mach, 0.3);
}

TEST(InterfaceDeck, ASeamJoinsTwoFacesOfOneBlock) {
  // One block whose imin and imax are joined to each other (an O-grid of one block, here on a box).
  std::string deck = two_boxes(
      "[connectivity]\nautomatic = false\n[[interface]]\nblocks = [\"left\", \"left\"]\n"
      "faces = [\"imin\", \"imax\"]\n[[interface]]\nblocks = [2, 2]\nfaces = [\"imin\", "
      "\"imax\"]\n");
  // Free both boxes' far-field faces in i for the seams.
  for (const std::string face : {"face = \"imin\"", "face = \"imax\""}) {
    const std::size_t at = deck.find(face);
    deck.replace(deck.rfind("kind = \"farfield\"", at), 17, "kind = \"symmetry\"");
  }
  EXPECT_NE(error_of(deck).find("are covered twice: by region 1"), std::string::npos) << error_of(deck);
  // Without those conditions the seams alone cover imin and imax.
  std::string seams = deck;
  for (const std::string face : {"  [[block.boundary]]\n  kind = \"symmetry\"\n  face = \"imin\"\n",
                                 "  [[block.boundary]]\n  kind = \"symmetry\"\n  face = \"imax\"\n"})
    seams.erase(seams.find(face), face.size());
  // They cover the faces, but a box's imin and imax do not meet: the check compares the vertices (as
  // the run would) and refuses the first seam, naming its line.
  const std::string e = error_of(seams);
  EXPECT_NE(e.find("f.toml:44: interface: the vertices of"), std::string::npos) << e;
  EXPECT_NE(e.find("do not coincide"), std::string::npos) << e;
}
