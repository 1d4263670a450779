// The deck side of generated stores ([[store]], case/store_deck.hpp): keys, presets and their overrides,
// the inch presets in other grid units, the blocks and boundary conditions produced, [[body]] naming a
// store's blocks, and the grids the run makes being the ones the checks saw.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "case/deck_table.hpp"
#include "case/flow_deck.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "coupling/flow_grids.hpp"
#include "coupling/store_config.hpp"
#include "grid/store_grids.hpp"

using namespace freeflight;
using namespace freeflight::deck;

namespace {

// A flow deck of one store (and `extra` tables); `head` goes into [freestream] (a dimensional deck's
// altitude and [reference]).
std::string deck_with(std::string_view store, std::string_view extra = "", std::string_view head = "",
                      bool overset = true) {
  return fmt::format(R"([case]
type = "flow"
[freestream]
mach = 0.6
{}
{}
{}
{}
[time]
steps = 2
)",
                     head, overset ? "[overset]" : "", store, extra);
}

coupling::FlowConfig parse(const std::string& text) {
  const auto d = Deck::parse(text, "s.toml");
  d->root().table("case").string("type");  // read by load_case before the flow sections
  return parse_flow_case(d->root());
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

constexpr std::string_view generic_ci = R"([[store]]
name = "s"
preset = "generic_store"
resolution = "ci"
)";

// A user store with every body key (a cone-cylinder, no fins) at small cell counts.
constexpr std::string_view user_body = R"([[store]]
name = "u"
resolution = "ci"
cg = [3.0, 0.0, 0.0]
interface = false
  [store.body]
  diameter = 1.0
  nose = "secant_ogive"
  nose_length = 1.5
  ogive_radius = 2.0
  cylinder_length = 3.0
  boattail_length = 0.5
  base_diameter = 0.8
  base = "rounded"
  base_length = 0.4
  topology = "quadrants"
  sector_quadrants = 4
  cells = [40, 12, 24]
  wall_spacing = 0.01
  growth_ratio = 1.2
  outer_distance = 1.5
  surface_spacing = 0.02
  roll = "10 deg"
  outer = "farfield"
)";

std::vector<std::string> names_of(const coupling::FlowConfig& cfg) {
  std::vector<std::string> n;
  for (const grid::StructuredBlock& g : coupling::make_grids(cfg)) n.push_back(g.name());
  return n;
}

}  // namespace

TEST(StoreDeck, EveryBodyKeyIsRead) {
  const coupling::FlowConfig cfg = parse(deck_with(user_body, "", "", false));
  ASSERT_EQ(cfg.stores.size(), 1u);
  const grid::StoreDescription& d = cfg.stores[0].description;
  const grid::BodyProfile& p = d.body.profile;
  EXPECT_EQ(d.name, "u");
  EXPECT_EQ(d.resolution, grid::GridResolution::ci);
  EXPECT_EQ(d.cg.x, 3.0);
  EXPECT_FALSE(d.interface_mesh);
  EXPECT_FALSE(d.fins.has_value());
  EXPECT_EQ(p.diameter, 1.0);
  EXPECT_EQ(p.nose, grid::NoseShape::secant_ogive);
  EXPECT_EQ(p.nose_length, 1.5);
  EXPECT_EQ(p.ogive_radius, 2.0);
  EXPECT_EQ(p.cylinder_length, 3.0);
  EXPECT_EQ(p.boattail_length, 0.5);
  EXPECT_EQ(p.base_diameter, 0.8);
  EXPECT_EQ(p.base, grid::BaseShape::rounded);
  EXPECT_EQ(p.base_length, 0.4);
  EXPECT_EQ(d.body.topology, grid::RevolutionTopology::quadrants);
  EXPECT_EQ(d.body.sector_quadrants, 4);
  EXPECT_EQ(d.body.axial_cells, 40);
  EXPECT_EQ(d.body.radial_cells, 12);
  EXPECT_EQ(d.body.around_cells, 24);
  EXPECT_EQ(d.body.wall_spacing, 0.01);
  EXPECT_EQ(d.body.growth_ratio, 1.2);
  EXPECT_EQ(d.body.outer_distance, 1.5);
  EXPECT_EQ(d.body.surface_spacing, 0.02);
  EXPECT_DOUBLE_EQ(d.body.roll, 10.0 * constants::deg);
  EXPECT_EQ(d.body.outer_role, grid::FaceRole::farfield);
  EXPECT_FALSE(cfg.stores[0].background.has_value());
}

TEST(StoreDeck, EveryFinInterfaceAndBackgroundKeyIsRead) {
  const std::string store = R"([[store]]
name = "f"
resolution = "coarse"
  [store.body]
  diameter = 2.0
  nose_length = 3.0
  cylinder_length = 10.0
  [store.fins]
  count = 3
  arrangement = "+"
  roll_offset = "5 deg"
  root_chord = 2.0
  tip_chord = 1.0
  span = 1.5
  le_sweep = "30 deg"
  root_le_x = 10.5
  hinge_x = 11.0
  section = "double_wedge"
  thickness = 0.08
  edges = "sharp"
  bevel = 0.2
  naca = "0012"
  cant = ["1 deg", "0 deg", "-1 deg"]
  root_depth = 0.2
  tip_cap = 0.1
  outer_distance = 0.6
  tip_extension = 0.5
  cells = [32, 8, 10, 4]
  wall_spacing = 0.005
  [store.interface]
  spacing = 0.25
  [store.background]
  kind = "translating"
  target_cells = 50000
  far_field = 2.0
  fall_distance = 20.0
  drift_distance = 8.0
  stretch = 1.2
  centre = [6.0, 1.0, 0.0]
)";
  const coupling::FlowConfig cfg = parse(deck_with(store));
  const grid::StoreDescription& d = cfg.stores[0].description;
  ASSERT_TRUE(d.fins.has_value());
  const grid::FinSetDescription& f = *d.fins;
  EXPECT_EQ(f.count, 3);
  EXPECT_EQ(f.arrangement, grid::FinArrangement::plus);
  EXPECT_DOUBLE_EQ(f.roll_offset, 5.0 * constants::deg);
  EXPECT_EQ(f.planform.root_chord, 2.0);
  EXPECT_EQ(f.planform.tip_chord, 1.0);
  EXPECT_EQ(f.planform.span, 1.5);
  EXPECT_DOUBLE_EQ(f.planform.le_sweep, 30.0 * constants::deg);
  EXPECT_EQ(f.root_le_x, 10.5);
  EXPECT_EQ(f.hinge_x, 11.0);
  EXPECT_EQ(f.section.shape, grid::FinSectionShape::double_wedge);
  EXPECT_EQ(f.section.thickness, 0.08);
  EXPECT_EQ(f.section.edges, grid::FinEdge::sharp);
  EXPECT_EQ(f.section.bevel, 0.2);
  EXPECT_EQ(f.section.naca, "0012");
  ASSERT_EQ(f.cant.size(), 3u);
  EXPECT_DOUBLE_EQ(f.cant[0], 1.0 * constants::deg);
  EXPECT_DOUBLE_EQ(f.cant[2], -1.0 * constants::deg);
  EXPECT_EQ(f.root_depth, 0.2);
  EXPECT_EQ(f.tip_cap, 0.1);
  EXPECT_EQ(f.outer_distance, 0.6);
  EXPECT_EQ(f.tip_extension, 0.5);
  EXPECT_EQ(f.chord_cells, 32);
  EXPECT_EQ(f.normal_cells, 8);
  EXPECT_EQ(f.span_cells, 10);
  EXPECT_EQ(f.tip_cells, 4);
  EXPECT_EQ(f.wall_spacing, 0.005);
  EXPECT_TRUE(d.interface_mesh);
  EXPECT_EQ(d.interface_spacing, 0.25);
  EXPECT_EQ(d.body.outer_role, grid::FaceRole::overset);  // inside the interface mesh
  ASSERT_TRUE(cfg.stores[0].background.has_value());
  const grid::BackgroundSizing& b = *cfg.stores[0].background;
  EXPECT_EQ(b.kind, grid::BackgroundKind::translating);
  EXPECT_EQ(b.target_cells, 50000);
  EXPECT_EQ(b.far_field_lengths, 2.0);
  EXPECT_EQ(b.fall_distance, 20.0);
  EXPECT_EQ(b.drift_distance, 8.0);
  EXPECT_EQ(b.stretch, 1.2);
  EXPECT_EQ(b.centre.x, 6.0);
  EXPECT_EQ(b.centre.y, 1.0);
}

TEST(StoreDeck, PresetKeysAreOverriddenOneByOne) {
  const std::string store = std::string(generic_ci) + R"(  [store.body]
  diameter = 2.5
  [store.fins]
  span = 2.0
)";
  const coupling::FlowConfig cfg = parse(deck_with(store));
  const grid::StoreDescription& d = cfg.stores[0].description;
  const grid::StoreDescription p = *grid::store_preset("generic_store", grid::GridResolution::ci);
  EXPECT_EQ(d.body.profile.diameter, 2.5);
  EXPECT_EQ(d.body.profile.nose_length, p.body.profile.nose_length);
  EXPECT_EQ(d.body.profile.cylinder_length, p.body.profile.cylinder_length);
  EXPECT_EQ(d.body.axial_cells, p.body.axial_cells);
  ASSERT_TRUE(d.fins && p.fins);
  EXPECT_EQ(d.fins->planform.span, 2.0);
  EXPECT_EQ(d.fins->planform.root_chord, p.fins->planform.root_chord);
  EXPECT_EQ(d.fins->hinge_x, p.fins->hinge_x);
  EXPECT_EQ(d.fins->count, p.fins->count);
  EXPECT_EQ(d.cg.x, p.cg.x);
}

TEST(StoreDeck, FinsAndInterfaceCanBeRemoved) {
  const std::string store = std::string(generic_ci) + "fins = false\ninterface = false\n";
  const coupling::FlowConfig cfg = parse(deck_with(store, "", "", false));
  EXPECT_FALSE(cfg.stores[0].description.fins.has_value());
  EXPECT_FALSE(cfg.stores[0].description.interface_mesh);
  // Alone, the body grid's outer face is the far field: no overset boundary, no [overset] needed.
  for (const coupling::FlowBlockConfig& b : cfg.blocks)
    for (const flow::BoundaryRegion& r : b.boundaries) EXPECT_NE(r.kind, flow::BcKind::overset);
  EXPECT_EQ(names_of(cfg).size(), 4u);
}

TEST(StoreDeck, MkCantOnFinsOneAndThree) {
  const coupling::FlowConfig cfg = parse(deck_with(R"([[store]]
name = "m"
preset = "mk84"
resolution = "ci"
cant = "2 deg"
)"));
  const grid::StoreDescription p =
      *grid::store_preset("mk84", grid::GridResolution::ci, 2.0 * constants::deg);
  ASSERT_TRUE(cfg.stores[0].description.fins && p.fins);
  EXPECT_EQ(cfg.stores[0].description.fins->cant, p.fins->cant);
}

// The presets are in inches: grid_unit = "in" keeps them bit for bit, "ft" divides every length by 12.
TEST(StoreDeck, PresetLengthsInTheDeckGridUnit) {
  const std::string head_in = "altitude = \"10000 ft\"\n[reference]\nlength = \"18 in\"\ngrid_unit = \"in\"";
  const std::string head_ft = "altitude = \"10000 ft\"\n[reference]\nlength = \"18 in\"\ngrid_unit = \"ft\"";
  const coupling::FlowConfig in = parse(deck_with(generic_ci, "", head_in));
  const coupling::FlowConfig ft = parse(deck_with(generic_ci, "", head_ft));
  const grid::StoreDescription p = *grid::store_preset("generic_store", grid::GridResolution::ci);
  const grid::StoreDescription& di = in.stores[0].description;
  const grid::StoreDescription& df = ft.stores[0].description;
  EXPECT_EQ(di.body.profile.diameter, p.body.profile.diameter);
  EXPECT_EQ(di.fins->planform.span, p.fins->planform.span);
  // One rounding of (0.0254 / 0.3048) times the length: within 2 ulp.
  EXPECT_NEAR(df.body.profile.diameter, p.body.profile.diameter / 12.0, 4e-16 * p.body.profile.diameter);
  EXPECT_NEAR(df.body.profile.nose_length, p.body.profile.nose_length / 12.0,
              4e-16 * p.body.profile.nose_length);
  EXPECT_NEAR(df.body.outer_distance, p.body.outer_distance / 12.0, 4e-16 * p.body.outer_distance);
  EXPECT_NEAR(df.fins->planform.span, p.fins->planform.span / 12.0, 4e-16 * p.fins->planform.span);
  EXPECT_NEAR(df.fins->hinge_x, p.fins->hinge_x / 12.0, 4e-16 * std::abs(p.fins->hinge_x));
  EXPECT_NEAR(df.cg.x, p.cg.x / 12.0, 4e-16 * std::abs(p.cg.x));
  EXPECT_EQ(df.body.axial_cells, p.body.axial_cells);  // counts are not lengths
  // And the grids in flow units agree: the same store either way (L_ref is the same 18 in).
  const std::vector<grid::StructuredBlock> gi = coupling::make_grids(in), gf = coupling::make_grids(ft);
  ASSERT_EQ(gi.size(), gf.size());
  const grid::StructuredBlock& a = gi[0];
  const grid::StructuredBlock& b = gf[0];
  ASSERT_EQ(a.cells(), b.cells());
  double worst = 0.0;
  for_each_index(a.vertex_box(), [&](int i, int j, int k) {
    worst = std::max(worst, norm(a.vertex(i, j, k) - b.vertex(i, j, k)));
  });
  EXPECT_LT(worst, 1e-12);  // round-off of the scaled lengths through the generator
}

TEST(StoreDeck, BlocksAndBoundariesFromTheFaceRoles) {
  const std::string store = std::string(generic_ci) + "  [store.background]\n  target_cells = 20000\n";
  const coupling::FlowConfig cfg = parse(deck_with(store));
  const std::vector<std::string> names = names_of(cfg);
  const std::vector<std::string> want = {"s.body_q1",   "s.body_q2",   "s.body_q3", "s.body_q4",
                                         "s.fin1",      "s.fin2",      "s.fin3",    "s.fin4",
                                         "s.interface", "s.background"};
  EXPECT_EQ(names, want);
  ASSERT_EQ(cfg.blocks.size(), want.size());
  for (std::size_t k = 0; k < cfg.blocks.size(); ++k) {
    EXPECT_EQ(cfg.blocks[k].source, coupling::BlockSource::store);
    EXPECT_EQ(cfg.blocks[k].store, 0);
    EXPECT_EQ(cfg.blocks[k].store_block, int(k));
  }
  auto kinds = [&](std::size_t k) {
    std::set<std::pair<flow::Side, flow::BcKind>> s;
    for (const flow::BoundaryRegion& r : cfg.blocks[k].boundaries) s.insert({r.side, r.kind});
    return s;
  };
  using flow::BcKind;
  using flow::Side;
  // A quadrant: wall at jmin, polar axes at both ends, overset outside, its cuts joined (no condition).
  const std::set<std::pair<Side, BcKind>> quadrant = {{Side::imin, BcKind::polar_axis},
                                                      {Side::imax, BcKind::polar_axis},
                                                      {Side::jmin, BcKind::tangent_wall},
                                                      {Side::jmax, BcKind::overset}};
  EXPECT_EQ(kinds(0), quadrant);
  // A fin: its wall, and overset outside, at the root plane and at the end beyond the tip.
  bool fin_wall = false;
  for (const flow::BoundaryRegion& r : cfg.blocks[4].boundaries) {
    fin_wall = fin_wall || r.kind == BcKind::tangent_wall;
    EXPECT_TRUE(r.kind == BcKind::tangent_wall || r.kind == BcKind::overset) << flow::to_string(r.kind);
  }
  EXPECT_TRUE(fin_wall);
  for (const std::size_t k : {std::size_t(8), std::size_t(9)}) {
    ASSERT_EQ(cfg.blocks[k].boundaries.size(), 6u);
    for (const flow::BoundaryRegion& r : cfg.blocks[k].boundaries)
      EXPECT_EQ(r.kind, k == 8 ? BcKind::overset : BcKind::farfield);
  }
}

TEST(StoreDeck, BodyNamingTheStoreGetsItsBlocks) {
  const std::string store = std::string(generic_ci) + "  [store.background]\n  target_cells = 20000\n";
  const coupling::FlowConfig whole = parse(deck_with(store, "[[body]]\nname = \"b\"\nblocks = [\"s\"]\n"));
  ASSERT_EQ(whole.bodies.size(), 1u);
  EXPECT_EQ(whole.bodies[0].blocks, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));  // not the background
  // Walls count in the body's loads.
  for (const flow::BoundaryRegion& r : whole.blocks[4].boundaries)
    if (r.kind == flow::BcKind::tangent_wall) {
      EXPECT_EQ(r.body, 0);
    }

  const coupling::FlowConfig parts = parse(
      deck_with(store,
                "[[body]]\nname = \"b\"\nblocks = [\"s.body\", \"s.interface\"]\n[[body]]\nname = \"f\"\n"
                "blocks = [\"s.fins\"]\n[[body]]\nname = \"g\"\nblocks = [\"s.background\"]\n"));
  ASSERT_EQ(parts.bodies.size(), 3u);
  EXPECT_EQ(parts.bodies[0].blocks, (std::vector<int>{0, 1, 2, 3, 8}));
  EXPECT_EQ(parts.bodies[1].blocks, (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(parts.bodies[2].blocks, (std::vector<int>{9}));

  const coupling::FlowConfig one = parse(deck_with(store, "[[body]]\nname = \"b\"\nblocks = [\"s.fin2\"]\n"));
  EXPECT_EQ(one.bodies[0].blocks, (std::vector<int>{5}));

  const std::string twice =
      error_of(deck_with(store, "[[body]]\nname = \"b\"\nblocks = [\"s\", \"s.fin1\"]\n"));
  EXPECT_NE(twice.find("already in body"), std::string::npos) << twice;
  const std::string unknown = error_of(deck_with(store, "[[body]]\nname = \"b\"\nblocks = [\"s.wings\"]\n"));
  EXPECT_NE(unknown.find("\"s.fins\""), std::string::npos) << unknown;
}

// The grids the run makes are those the deck's checks generated, bit for bit (one description, one
// generator).
TEST(StoreDeck, RunGridsAreTheGeneratedOnes) {
  const std::string store = std::string(generic_ci) + "  [store.background]\n  target_cells = 20000\n";
  const coupling::FlowConfig cfg = parse(deck_with(store));
  const std::vector<grid::StructuredBlock> run = coupling::make_grids(cfg);
  const std::vector<grid::GeneratedBlock> direct = coupling::store_blocks(cfg.stores[0]);
  ASSERT_EQ(run.size(), direct.size());
  for (std::size_t k = 0; k < run.size(); ++k) {
    ASSERT_EQ(run[k].cells(), direct[k].grid.cells());
    EXPECT_EQ(run[k].name(), direct[k].grid.name());
    EXPECT_TRUE(run[k].vertices().storage() == direct[k].grid.vertices().storage()) << run[k].name();
  }
}

TEST(StoreDeck, StoreBlockNamesMustBeNew) {
  const std::string block = R"([[block]]
name = "s.fin1"
generator = "box"
cells = [2, 2, 2]
lo = [100.0, 0.0, 0.0]
hi = [101.0, 1.0, 1.0]
  [[block.boundary]]
  kind = "farfield"
  face = "imin"
)";
  const std::string e = error_of(deck_with(std::string(generic_ci), block));
  EXPECT_NE(e.find("has the name of block 1 's.fin1'"), std::string::npos) << e;
  const std::string two = error_of(deck_with(std::string(generic_ci) + std::string(generic_ci)));
  EXPECT_NE(two.find("has the name of block"), std::string::npos) << two;
}

TEST(StoreDeck, OversetRolesNeedOverset) {
  const std::string e = error_of(deck_with(generic_ci, "", "", false));
  EXPECT_NE(e.find("s.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("needs an [overset] table"), std::string::npos) << e;
  const std::string j = error_of(deck_with(generic_ci, "[connectivity]\nautomatic = false\n"));
  EXPECT_NE(j.find("automatic = true"), std::string::npos) << j;
}

TEST(StoreDeck, ProfileTableAndSeam) {
  const coupling::FlowConfig cfg = parse(deck_with(R"([[store]]
name = "t"
resolution = "ci"
interface = false
  [store.body]
  table = [[0.0, 0.0], [2.0, 0.5], [6.0, 0.5], [6.5, 0.0]]
  topology = "seam"
  cells = [48, 12, 24]
  outer_distance = 1.0
)",
                                                   "", "", false));
  const grid::BodyProfile& p = cfg.stores[0].description.body.profile;
  ASSERT_EQ(p.table.size(), 4u);
  EXPECT_EQ(p.table[1][0], 2.0);
  EXPECT_EQ(p.table[1][1], 0.5);
  EXPECT_EQ(names_of(cfg), (std::vector<std::string>{"t.body"}));
  // One block: its seam joined (no condition), the far field outside without an interface mesh.
  std::set<flow::BcKind> kinds;
  for (const flow::BoundaryRegion& r : cfg.blocks[0].boundaries) kinds.insert(r.kind);
  EXPECT_EQ(kinds, (std::set<flow::BcKind>{flow::BcKind::polar_axis, flow::BcKind::tangent_wall,
                                           flow::BcKind::farfield}));
}

TEST(StoreDeck, SectorHasSymmetryCuts) {
  const coupling::FlowConfig cfg = parse(deck_with(R"([[store]]
name = "q"
preset = "generic_store"
resolution = "ci"
fins = false
interface = false
  [store.body]
  sector_quadrants = 2
)",
                                                   "", "", false));
  EXPECT_EQ(names_of(cfg), (std::vector<std::string>{"q.body_q1", "q.body_q2"}));
  int symmetry = 0;
  for (const coupling::FlowBlockConfig& b : cfg.blocks)
    for (const flow::BoundaryRegion& r : b.boundaries) symmetry += r.kind == flow::BcKind::symmetry;
  EXPECT_EQ(symmetry, 2);  // the two open cuts: kmin of the first quadrant, kmax of the second
}

// The overrides are in the deck's grid units: not scaled like the preset's inches.
TEST(StoreDeck, OverridesAreInGridUnits) {
  const std::string head_ft = "altitude = \"10000 ft\"\n[reference]\nlength = \"18 in\"\ngrid_unit = \"ft\"";
  const coupling::FlowConfig ft =
      parse(deck_with(std::string(generic_ci) + "  [store.body]\n  diameter = 0.2\n", "", head_ft));
  EXPECT_EQ(ft.stores[0].description.body.profile.diameter, 0.2);
}

// The background's centre: the CG where the store's body holds it at t = 0 (here a pitch oscillation
// about the origin whose mean angle, 90 deg about z, takes the CG (4, 0, 0) to (0, 4, 0)), unless given.
TEST(StoreDeck, BackgroundCentredOnTheCgAtTheBodysPose) {
  const std::string store = std::string(generic_ci) + "  [store.background]\n  target_cells = 20000\n";
  const std::string body = R"([[body]]
name = "b"
blocks = ["s"]
  [body.motion]
  kind = "oscillation"
  axis = [0.0, 0.0, 1.0]
  point = [0.0, 0.0, 0.0]
  mean_angle = "90 deg"
  amplitude = "1 deg"
  frequency = 0.1
)";
  std::string text = deck_with(store, body);
  text.replace(text.find("[time]\n"), 7, "[time]\nintegrator = \"bdf2\"\ndt = 0.01\n");
  const coupling::FlowConfig cfg = parse(text);
  const Vec3 c = cfg.stores[0].background->centre;
  // cos(90 deg) in floating point is 6e-17: the x of the rotated CG is round-off of 4.
  EXPECT_NEAR(c.x, 0.0, 1e-14);
  EXPECT_NEAR(c.y, 4.0, 1e-14);
  EXPECT_NEAR(c.z, 0.0, 1e-14);
  const coupling::FlowConfig fixed = parse(deck_with(store, "[[body]]\nname = \"b\"\nblocks = [\"s\"]\n"));
  EXPECT_EQ(fixed.stores[0].background->centre.x, 4.0);
}

// The deck records the generated background's uniform core: its ends are vertices of the background,
// the cells inside it all of one width, those next to it outside wider; the store's sphere at its
// start is inside, and out once the CG has drifted past the core's +x end.
TEST(StoreDeck, BackgroundCoreIsTheGeneratedBoxsUniformPart) {
  const std::string store = std::string(generic_ci) +
                            "  [store.background]\n  kind = \"translating\"\n  target_cells = 40000\n"
                            "  fall_distance = 10.0\n  drift_distance = 6.0\n";
  const coupling::FlowConfig cfg = parse(deck_with(store));
  ASSERT_TRUE(cfg.stores[0].background_core.has_value());
  const coupling::BackgroundCore core = *cfg.stores[0].background_core;
  const std::vector<grid::GeneratedBlock> blocks = coupling::store_blocks(cfg.stores[0]);
  const grid::StructuredBlock& bg = blocks.back().grid;
  ASSERT_EQ(blocks.back().component, grid::GridComponent::background);
  const std::array<int, 3> n = bg.cells();
  double h = 0.0;
  for (int d = 0; d < 3; ++d) {
    std::vector<double> x;
    for (int c = 0; c <= n[std::size_t(d)]; ++c) {
      const int i = d == 0 ? c : 0, j = d == 1 ? c : 0, k = d == 2 ? c : 0;
      x.push_back(bg.vertex(i, j, k)[d]);
    }
    const auto lo =
        std::find_if(x.begin(), x.end(), [&](double v) { return std::abs(v - core.lo[d]) < 1e-9; });
    const auto hi =
        std::find_if(x.begin(), x.end(), [&](double v) { return std::abs(v - core.hi[d]) < 1e-9; });
    ASSERT_TRUE(lo != x.end() && hi != x.end()) << "axis " << d;
    h = *(lo + 1) - *lo;
    for (auto it = lo; it + 1 <= hi; ++it) EXPECT_NEAR(*(it + 1) - *it, h, 1e-9 * h) << "axis " << d;
    if (lo != x.begin()) {
      EXPECT_GT(*lo - *(lo - 1), 1.01 * h) << "axis " << d;
    }
    if (hi + 1 != x.end()) {
      EXPECT_GT(*(hi + 1) - *hi, 1.01 * h) << "axis " << d;
    }
  }
  // Whole cells rounded out: the fall (-y) and the drift (+x) widen the core by them, within a cell.
  EXPECT_GT(core.hi.y - core.lo.y, core.hi.z - core.lo.z + 10.0 - h - 1e-9);
  EXPECT_GT(core.hi.x - core.lo.x, core.hi.z - core.lo.z + 6.0 - h - 1e-9);
  const Vec3 start = cfg.stores[0].background->centre;
  EXPECT_EQ(coupling::axis_leaving_core(core, start), -1);
  EXPECT_EQ(coupling::axis_leaving_core(core, start + Vec3{5.9, -9.9, 0.0}), -1);
  EXPECT_EQ(
      coupling::axis_leaving_core(core, start + Vec3{core.hi.x - start.x - core.radius + 0.01, 0.0, 0.0}), 0);
  EXPECT_EQ(
      coupling::axis_leaving_core(core, start + Vec3{0.0, core.lo.y - start.y + core.radius - 0.01, 0.0}), 1);
  EXPECT_EQ(coupling::axis_leaving_core(core, start + Vec3{0.0, 0.0, core.hi.z - start.z}), 2);
}

// A pinned store stays where it is: a fall or a drift for its background is refused, as is a negative
// drift; a translating background without a drift has none.
TEST(StoreDeck, DriftDistanceOnlyForATranslatingBackground) {
  const auto with = [](std::string_view keys) {
    return deck_with(std::string(generic_ci) + "  [store.background]\n  target_cells = 20000\n" +
                     std::string(keys));
  };
  EXPECT_NE(error_of(with("  drift_distance = 5.0\n"))
                .find("s.toml:13:20: store[1].background.drift_distance: found 5.0, expected no "
                      "drift_distance with kind = \"pinned\""),
            std::string::npos)
      << error_of(with("  drift_distance = 5.0\n"));
  EXPECT_NE(error_of(with("  kind = \"translating\"\n  fall_distance = 10.0\n  drift_distance = -1.0\n"))
                .find("store[1].background.drift_distance: found -1.0, expected a downstream drift >= 0 "
                      "(grid units; 0: none)"),
            std::string::npos);
  const coupling::FlowConfig cfg = parse(with("  kind = \"translating\"\n  fall_distance = 10.0\n"));
  EXPECT_EQ(cfg.stores[0].background->drift_distance, 0.0);
}

// overset_priority in [[store]] is every store block's but the background's, which takes its own from
// [store.background] (the tables their blocks are read from).
TEST(StoreDeck, OversetPriorityOfTheStoreAndItsBackground) {
  const std::string store = std::string(generic_ci) +
                            "overset_priority = 2\n  [store.background]\n  target_cells = 20000\n"
                            "  overset_priority = -1\n";
  const coupling::FlowConfig cfg = parse(deck_with(store));
  ASSERT_EQ(cfg.overset.priority.size(), 10u);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(cfg.overset.priority[k], 2) << k;
  EXPECT_EQ(cfg.overset.priority[9], -1);
}
