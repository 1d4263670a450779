#include "case/overset_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "grid/plot3d.hpp"

namespace freeflight::deck {

namespace {

// Beyond a few layers the receivers only cost donor searches; 16 is far past any use, and bounds a slip
// (a cell count written for a layer count) before it is narrowed to int.
constexpr std::int64_t max_fringe_layers = 16;
// Far more orphans than any grid has cells is a slip; the bound keeps the count within long.
constexpr std::int64_t max_orphan_limit = 1'000'000'000'000;
// Priorities only compare with each other: a wide range of small integers is plenty.
constexpr std::int64_t max_priority = 1'000'000;
// The tolerance is relative to a body's size: 1e-3 of it is already a visible band around the surface,
// so a larger value is a slip (an absolute length written).
constexpr double max_on_surface_tolerance = 1e-3;

std::string quoted_names(const std::vector<BlockTables>& tables) {
  std::string s;
  for (const BlockTables& t : tables) s += fmt::format("{}\"{}\"", s.empty() ? "" : ", ", t.name);
  return s;
}

// The 0-based deck block a closing surface names (by name or 1-based number).
int closing_block(const Table& c, const std::vector<BlockTables>& tables) {
  const Table::NameOrNumber n = c.name_or_number("block", "a block");
  if (n.name.empty()) {
    if (n.number < 1 || n.number > std::int64_t(tables.size()))
      c.fail("block", fmt::format("found {}, expected a block number 1 to {} (the deck's [[block]] tables)",
                                  n.number, tables.size()));
    return int(n.number - 1);
  }
  for (std::size_t k = 0; k < tables.size(); ++k)
    if (tables[k].name == n.name) return int(k);
  c.fail("block",
         fmt::format("found \"{}\", expected one of the deck's blocks: {}", n.name, quoted_names(tables)));
}

// A closing surface's file: a Plot3D grid whose every block is a sheet (one vertex along exactly one
// direction, at least two along the others), read now so that a bad file stops `check` and `run` before
// they write anything.
std::filesystem::path closing_file(const Table& c) {
  const std::filesystem::path file = c.file_path("file");
  const std::string expected =
      "a Plot3D file (relative to the deck) whose blocks are sheets, one vertex thick along one direction";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    c.fail("file",
           fmt::format("found {}, expected {}: there is no file {}", c.raw("file"), expected, file.string()));
  grid::Plot3dGrid g;
  try {
    g = grid::read_plot3d(file);
  } catch (const InputError& e) {
    c.fail("file", fmt::format("found {}, expected {}: {}", c.raw("file"), expected, e.what()));
  }
  if (g.blocks.empty())
    c.fail("file", fmt::format("found {}, expected {}: the file has no blocks", c.raw("file"), expected));
  for (std::size_t b = 0; b < g.blocks.size(); ++b) {
    const std::array<int, 3>& d = g.blocks[b].dims;
    const bool sheet = std::count(d.begin(), d.end(), 1) == 1 &&
                       std::count_if(d.begin(), d.end(), [](int n) { return n >= 2; }) == 2;
    if (!sheet)
      c.fail("file", fmt::format("found {}, expected {}: block {} of the file has {} x {} x {} vertices",
                                 c.raw("file"), expected, b + 1, d[0], d[1], d[2]));
  }
  return file;
}

// The `overset` regions of the deck (the kind named in [[block.boundary]], or a CGNS patch mapped to it).
struct OversetRegion {
  std::size_t block = 0, region = 0;
};
std::optional<OversetRegion> first_overset_region(const coupling::FlowConfig& cfg) {
  for (std::size_t k = 0; k < cfg.blocks.size(); ++k)
    for (std::size_t r = 0; r < cfg.blocks[k].boundaries.size(); ++r)
      if (cfg.blocks[k].boundaries[r].kind == flow::BcKind::overset) return OversetRegion{k, r};
  return std::nullopt;
}

[[noreturn]] void refuse_overset_region(const OversetRegion& o, const coupling::FlowConfig& cfg,
                                        const std::vector<BlockTables>& tables) {
  const BlockTables& t = tables[o.block];
  const std::string why =
      "an overset boundary receives its values from the grids it overlaps, which needs an [overset] table "
      "(see docs/overset.md)";
  // The deck's own [[block.boundary]] tables come first; the rest are a CGNS file's patches.
  if (o.region < t.block.tables("boundary").size())
    t.boundaries[o.region].fail("kind",
                                fmt::format("found \"overset\" in a deck without [overset]: {}", why));
  t.block.fail(
      "file",
      fmt::format("found {}, whose boundary patch on face {} is mapped to \"overset\" in a deck "
                  "without [overset]: {}",
                  t.block.raw("file"), flow::to_string(cfg.blocks[o.block].boundaries[o.region].side), why));
}

// overset_priority of every [[block]] and group of every [[body]]: read (so that they are known keys) and
// refused without [overset], where they would do nothing.
void read_hierarchy(const Table& root, const std::vector<BlockTables>& tables,
                    const std::vector<int>& body_table, bool enabled, coupling::OversetConfig& o) {
  std::vector<int> priority(tables.size(), 0);
  bool any_priority = false;
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const Table& b = tables[k].block;
    if (!b.has("overset_priority")) continue;
    if (!enabled)
      b.fail("overset_priority",
             fmt::format("found {} in a deck without [overset], expected it only in an overset deck (a "
                         "priority decides which of overlapping grids solves)",
                         b.raw("overset_priority")));
    priority[k] = int(b.integer_in("overset_priority", -max_priority, max_priority,
                                   fmt::format("an integer priority -{0} to {0} (default 0; higher wins the "
                                               "overlap)",
                                               max_priority)));
    any_priority = true;
  }
  if (any_priority) o.priority = std::move(priority);

  const std::vector<Table> bodies = root.tables("body");
  std::vector<int> group(bodies.size(), -1);
  bool any_group = false;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Table& b = bodies[i];
    if (!b.has("group")) continue;
    if (!enabled)
      b.fail("group", fmt::format("found {} in a deck without [overset], expected it only in an overset "
                                  "deck (a body's super dynamic group: a store and its hinged parts)",
                                  b.raw("group")));
    const std::string name = b.string("group");
    b.expect(!name.empty(), "group", "a non-empty group name");
    const auto it = std::find(o.group_names.begin(), o.group_names.end(), name);
    group[i] = int(it - o.group_names.begin());
    if (it == o.group_names.end()) o.group_names.push_back(name);
    any_group = true;
  }
  // A free-flight store with hinged components and no group of its own: its components' flow bodies and
  // its own form one super dynamic group, named after it, so that their grids count as one assembly
  // (the donor search prefers a receiver's own assembly's grids, overset/assembly.hpp).
  if (enabled)
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (group[i] >= 0 || std::count(body_table.begin(), body_table.end(), int(i)) < 2) continue;
      const std::string name = bodies[i].string("name") + " and its components";
      const auto it = std::find(o.group_names.begin(), o.group_names.end(), name);
      group[i] = int(it - o.group_names.begin());
      if (it == o.group_names.end()) o.group_names.push_back(name);
      any_group = true;
    }
  if (!any_group) return;
  // Per body: its table's group (a free-flight deck's components have bodies of their own).
  o.body_group.clear();
  for (const int t : body_table)
    o.body_group.push_back(t >= 0 && t < int(group.size()) ? group[std::size_t(t)] : -1);
}

}  // namespace

void parse_overset(const Table& root, const std::vector<BlockTables>& tables,
                   const std::vector<int>& body_table, coupling::FlowConfig& cfg) {
  coupling::OversetConfig& o = cfg.overset;
  o = {};
  const std::optional<Table> ov = root.optional_table("overset");
  o.enabled = ov.has_value();
  read_hierarchy(root, tables, body_table, o.enabled, o);
  const std::optional<OversetRegion> region = first_overset_region(cfg);
  if (!ov) {
    if (region) refuse_overset_region(*region, cfg, tables);
    return;
  }
  if (cfg.blocks.size() < 2)
    root.fail("overset",
              fmt::format("found [overset] in a deck of one block{}, expected at least two overlapping "
                          "blocks: nothing can overlap a single grid (remove [overset] or add a grid)",
                          region ? " (its overset boundary would have no grid to receive from)" : ""));

  overset::AssemblyOptions& a = o.assembly;
  a.fringe_layers = int(ov->integer_in_or(
      "fringe_layers", 2, max_fringe_layers, a.fringe_layers,
      fmt::format("2 to {} fringe layers (the MUSCL stencil reaches two cells: 2 is the least)",
                  max_fringe_layers)));
  a.minimise_overlap = ov->boolean_or("minimise_overlap", a.minimise_overlap);
  o.cap_open_surfaces = ov->boolean_or("cap_open_surfaces", o.cap_open_surfaces);
  o.max_orphans = long(ov->integer_in_or("max_orphans", 0, max_orphan_limit, o.max_orphans,
                                         "0 or more orphans allowed in a step (more stop the run)"));
  a.on_surface_tolerance = ov->number_or("on_surface_tolerance", a.on_surface_tolerance);
  ov->expect(a.on_surface_tolerance > 0.0 && a.on_surface_tolerance < max_on_surface_tolerance,
             "on_surface_tolerance", "a tolerance 0 < tol < 1e-3, relative to a body's size (default 1e-10)");

  for (const Table& c : ov->tables("closing_surface")) {
    coupling::ClosingSurfaceConfig s;
    s.origin = file_line(c);
    s.block = closing_block(c, tables);
    s.file = closing_file(c);
    o.closing_surfaces.push_back(std::move(s));
  }
}

}  // namespace freeflight::deck
