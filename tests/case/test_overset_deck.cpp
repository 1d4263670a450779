#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "case/deck_table.hpp"
#include "case/flow_deck.hpp"
#include "coupling/flow_run.hpp"
#include "coupling/restart_deck.hpp"
#include "grid/plot3d.hpp"

using namespace freeflight;
using namespace freeflight::deck;
namespace fs = std::filesystem;

namespace {

fs::path test_dir() {
  const fs::path dir = fs::temp_directory_path() / "ff_test_overset_deck";
  fs::create_directories(dir);
  return dir;
}

// A box block `name` from lo to hi: the first face `first`, the others `rest`, and `extra` keys.
std::string box(std::string_view name, std::string_view lo, std::string_view hi, std::string_view first,
                std::string_view rest, std::string_view extra = "") {
  std::string s = fmt::format(
      "[[block]]\nname = \"{}\"\ngenerator = \"box\"\ncells = [4, 4, 2]\nlo = {}\nhi = "
      "{}\n{}",
      name, lo, hi, extra);
  const char* faces[] = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
  for (int f = 0; f < 6; ++f)
    s += fmt::format("  [[block.boundary]]\n  kind = \"{}\"\n  face = \"{}\"\n", f == 0 ? first : rest,
                     faces[f]);
  return s;
}

const char* head = "[case]\ntype = \"flow\"\n[freestream]\nmach = 0.8\n";
const char* unsteady = "[time]\nintegrator = \"bdf2\"\nsteps = 4\ndt = 0.1\n";

// A background box and an inner store box whose outer faces are overset boundaries.
std::string two_boxes(std::string_view store_extra = "", std::string_view background_extra = "") {
  return box("background", "[0, 0, 0]", "[4, 4, 4]", "farfield", "farfield", background_extra) +
         box("store", "[1, 1, 1]", "[2, 2, 2]", "tangent_wall", "overset", store_extra);
}

coupling::FlowConfig parse_in_dir(const std::string& text) {
  const auto d = Deck::parse(text, test_dir() / "overset.toml");
  d->root().table("case").string("type");  // read by load_case before the flow sections
  return parse_flow_case(d->root());
}

std::string error_of(const std::string& text) {
  try {
    parse_in_dir(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A Plot3D file of `blocks`, each ni x nj x nk vertices of a unit square sheet (or a solid when no
// direction is 1).
void write_surface(const fs::path& file, std::vector<std::array<int, 3>> dims) {
  std::vector<grid::Plot3dGridBlock> blocks;
  for (const std::array<int, 3>& d : dims) {
    grid::Plot3dGridBlock b;
    b.dims = d;
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i) {
          b.x.push_back(1.0 + double(i) / std::max(1, d[0] - 1));
          b.y.push_back(1.0 + double(j) / std::max(1, d[1] - 1));
          b.z.push_back(1.0 + double(k) / std::max(1, d[2] - 1));
        }
    blocks.push_back(std::move(b));
  }
  grid::write_plot3d(file, blocks, grid::Plot3dFormat{});
}

}  // namespace

TEST(OversetDeck, WithoutOversetTableTheRunIsNotOverset) {
  const coupling::FlowConfig cfg =
      parse_in_dir(std::string(head) + box("background", "[0, 0, 0]", "[4, 4, 4]", "farfield", "farfield") +
                   box("store", "[1, 1, 1]", "[2, 2, 2]", "tangent_wall", "farfield") + unsteady);
  EXPECT_FALSE(cfg.overset.enabled);
  EXPECT_TRUE(cfg.overset.priority.empty());
  EXPECT_TRUE(cfg.overset.body_group.empty());
  EXPECT_TRUE(cfg.overset.closing_surfaces.empty());
}

TEST(OversetDeck, AnEmptyOversetTableGivesTheDefaults) {
  const coupling::FlowConfig cfg = parse_in_dir(std::string(head) + two_boxes() + "[overset]\n" + unsteady);
  const coupling::OversetConfig& o = cfg.overset;
  EXPECT_TRUE(o.enabled);
  EXPECT_EQ(o.assembly.fringe_layers, 2);
  EXPECT_TRUE(o.assembly.minimise_overlap);
  EXPECT_TRUE(o.cap_open_surfaces);
  EXPECT_EQ(o.max_orphans, 0);
  EXPECT_EQ(o.assembly.on_surface_tolerance, 1e-10);
  EXPECT_TRUE(o.priority.empty());  // no block sets one: all 0
  EXPECT_TRUE(o.body_group.empty());
  EXPECT_TRUE(o.group_names.empty());
  EXPECT_TRUE(o.closing_surfaces.empty());
  // The overset regions stay overset boundaries of the store.
  ASSERT_EQ(cfg.blocks[1].boundaries.size(), 6u);
  EXPECT_EQ(cfg.blocks[1].boundaries[1].kind, flow::BcKind::overset);
}

TEST(OversetDeck, EveryKeyIsRead) {
  write_surface(test_dir() / "root.xyz", {{3, 4, 1}, {1, 2, 2}});
  const std::string text =
      std::string(head) + two_boxes("overset_priority = 3\n") +
      box("fin", "[2, 1, 1]", "[3, 2, 2]", "tangent_wall", "overset", "overset_priority = -1\n") + R"(
[[body]]
name = "store"
blocks = ["store"]
group = "carriage"
[[body]]
name = "lone"
blocks = ["background"]
[[body]]
name = "fin"
blocks = ["fin"]
group = "carriage"
[overset]
fringe_layers = 3
minimise_overlap = false
cap_open_surfaces = false
max_orphans = 12
on_surface_tolerance = 1e-8
[[overset.closing_surface]]
block = "fin"
file = "root.xyz"
[[overset.closing_surface]]
block = 2
file = "root.xyz"
)" + unsteady;
  const coupling::FlowConfig cfg = parse_in_dir(text);
  const coupling::OversetConfig& o = cfg.overset;
  EXPECT_TRUE(o.enabled);
  EXPECT_EQ(o.assembly.fringe_layers, 3);
  EXPECT_FALSE(o.assembly.minimise_overlap);
  EXPECT_FALSE(o.cap_open_surfaces);
  EXPECT_EQ(o.max_orphans, 12);
  EXPECT_EQ(o.assembly.on_surface_tolerance, 1e-8);
  EXPECT_EQ(o.priority, (std::vector<int>{0, 3, -1}));  // one per deck block, 0 where not given
  EXPECT_EQ(o.group_names, (std::vector<std::string>{"carriage"}));
  EXPECT_EQ(o.body_group, (std::vector<int>{0, -1, 0}));  // per body; the lone body in none
  ASSERT_EQ(o.closing_surfaces.size(), 2u);
  EXPECT_EQ(o.closing_surfaces[0].block, 2);                       // by name: the third block
  EXPECT_EQ(o.closing_surfaces[1].block, 1);                       // by 1-based number
  EXPECT_EQ(o.closing_surfaces[0].file, test_dir() / "root.xyz");  // relative to the deck
  EXPECT_NE(o.closing_surfaces[0].origin.find("overset.toml:"), std::string::npos)
      << o.closing_surfaces[0].origin;

  // The check summary names them.
  const std::string s = coupling::describe_overset(cfg);
  EXPECT_NE(s.find("3 fringe layers, overlap minimisation off, open wall surfaces left open, at most 12"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("block 1: 0, block 2: 3, block 3: -1"), std::string::npos) << s;
  EXPECT_NE(s.find("root.xyz closes the body of block 3's superblock"), std::string::npos) << s;
  EXPECT_NE(s.find("group 'carriage': bodies 'store', 'fin'"), std::string::npos) << s;
}

// A restart must not change the assembly: the settings are physics entries of the checkpoint, the
// orphan limit a stop condition, a closing surface known by its file's contents.
TEST(OversetDeck, RestartEntriesCarryTheOversetSettings) {
  write_surface(test_dir() / "cap.xyz", {{3, 3, 1}});
  const std::string base = std::string(head) + two_boxes() + unsteady;
  auto overset = [&](std::string_view keys) {
    return fmt::format("{}[overset]\n{}[[overset.closing_surface]]\nblock = \"store\"\nfile = \"cap.xyz\"\n",
                       base, keys);
  };
  const std::vector<std::uint64_t> hashes{1, 2};
  auto entries = [&](const std::string& text) {
    return coupling::flow_deck_entries(parse_in_dir(text), hashes);
  };
  // A deck without [overset] has no overset entries (older checkpoints keep restarting). The base deck
  // has overset boundaries, so it is read without them.
  const std::string plain = std::string(head) +
                            box("background", "[0, 0, 0]", "[4, 4, 4]", "farfield", "farfield") +
                            box("store", "[1, 1, 1]", "[2, 2, 2]", "tangent_wall", "farfield") + unsteady;
  for (const coupling::DeckEntry& e : entries(plain)) EXPECT_EQ(e.key.find("overset"), std::string::npos);

  const std::vector<coupling::DeckEntry> a = entries(overset(""));
  const std::vector<coupling::DeckEntry> more_layers = entries(overset("fringe_layers = 3\n"));
  EXPECT_NE(coupling::physics_fingerprint(a), coupling::physics_fingerprint(more_layers));
  EXPECT_FALSE(coupling::compare_decks(a, more_layers, 2).refused.empty());
  // The orphan limit may change in a restart.
  const std::vector<coupling::DeckEntry> orphans = entries(overset("max_orphans = 4\n"));
  const coupling::DeckChanges c = coupling::compare_decks(a, orphans, 2);
  EXPECT_TRUE(c.refused.empty());
  EXPECT_EQ(c.allowed.size(), 1u);
  // Another surface in the same file is another physics.
  write_surface(test_dir() / "cap.xyz", {{4, 3, 1}});
  EXPECT_NE(coupling::physics_fingerprint(a), coupling::physics_fingerprint(entries(overset(""))));
}

TEST(OversetDeck, RefusalsNameTheKey) {
  const std::string deck = std::string(head) + two_boxes();
  EXPECT_NE(error_of(deck + unsteady).find("kind: found \"overset\" in a deck without [overset]"),
            std::string::npos);
  EXPECT_NE(error_of(deck + "[overset]\nfringe_layers = 1\n" + unsteady)
                .find("overset.fringe_layers: found 1, expected 2 to 16 fringe layers"),
            std::string::npos);
  EXPECT_NE(error_of(deck + "[overset]\nmax_orphans = -1\n" + unsteady).find("overset.max_orphans: found -1"),
            std::string::npos);
  EXPECT_NE(error_of(deck + "[overset]\non_surface_tolerance = 0\n" + unsteady)
                .find("overset.on_surface_tolerance: found 0, expected a tolerance 0 < tol < 1e-3"),
            std::string::npos);
  EXPECT_NE(error_of(deck + "[overset]\nfringe_layer = 3\n" + unsteady)
                .find("overset.fringe_layer: unknown key (did you mean \"fringe_layers\"?)"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(head) + box("only", "[0, 0, 0]", "[1, 1, 1]", "farfield", "farfield") +
                     "[overset]\n" + unsteady)
                .find("nothing can overlap a single grid"),
            std::string::npos);
  EXPECT_NE(error_of(deck + "[overset]\n[[overset.closing_surface]]\nblock = \"fin\"\nfile = \"x.xyz\"\n" +
                     unsteady)
                .find("overset.closing_surface[1].block: found \"fin\", expected one of the deck's blocks"),
            std::string::npos);
  EXPECT_NE(
      error_of(deck + "[overset]\n[[overset.closing_surface]]\nblock = 3\nfile = \"x.xyz\"\n" + unsteady)
          .find("found 3, expected a block number 1 to 2"),
      std::string::npos);
  EXPECT_NE(
      error_of(deck + "[overset]\n[[overset.closing_surface]]\nblock = \"store\"\nfile = \"none.xyz\"\n" +
               unsteady)
          .find("there is no file"),
      std::string::npos);
  // A surface file whose second block is a solid, not a sheet; a block one vertex thick in two
  // directions (a line) is no sheet either.
  write_surface(test_dir() / "solid.xyz", {{3, 3, 1}, {2, 3, 2}});
  write_surface(test_dir() / "line.xyz", {{3, 1, 1}});
  for (const char* f : {"solid.xyz", "line.xyz"}) {
    const std::string e = error_of(
        deck + fmt::format("[overset]\n[[overset.closing_surface]]\nblock = \"store\"\nfile = \"{}\"\n", f) +
        unsteady);
    EXPECT_NE(e.find("whose blocks are sheets"), std::string::npos) << e;
    EXPECT_NE(e.find(std::string(f) == "solid.xyz" ? "block 2 of the file has 2 x 3 x 2 vertices"
                                                   : "block 1 of the file has 3 x 1 x 1 vertices"),
              std::string::npos)
        << e;
  }
  const std::string plain =
      std::string(head) +
      box("background", "[0, 0, 0]", "[4, 4, 4]", "farfield", "farfield", "overset_priority = 1\n") +
      box("store", "[1, 1, 1]", "[2, 2, 2]", "tangent_wall", "farfield");
  EXPECT_NE(error_of(plain + unsteady).find("block[1].overset_priority: found 1 in a deck without [overset]"),
            std::string::npos);
}

TEST(OversetDeck, AGroupNeedsAName) {
  const std::string e =
      error_of(std::string(head) + two_boxes() +
               "[[body]]\nname = \"store\"\nblocks = [\"store\"]\ngroup = \"\"\n[overset]\n" + unsteady);
  EXPECT_NE(e.find("body[1].group: found \"\", expected a non-empty group name"), std::string::npos) << e;
}
