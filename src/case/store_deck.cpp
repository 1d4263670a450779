#include "case/store_deck.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "coupling/frame_motion.hpp"
#include "coupling/store_config.hpp"

namespace freeflight::deck {

namespace {

using grid::StoreDescription;

// Cells per direction of a generated block, bounded before narrowing (as [[block]] cells).
constexpr std::int64_t max_cells = 100'000;
// A background of more cells than this is a slip (a length written for a count); the memory check
// refuses what this machine cannot hold.
constexpr std::int64_t max_target_cells = 2'000'000'000;
constexpr double inch = 0.0254;

std::string quoted(const std::vector<std::string_view>& names) {
  std::string s;
  for (std::string_view n : names) s += fmt::format("{}\"{}\"", s.empty() ? "" : ", ", n);
  return s;
}

[[noreturn]] void store_error(const Table& s, const std::string& name, std::string_view message) {
  throw InputError(fmt::format("{}: store '{}': {}", s.where(), name, message));
}

// A length in grid units: a plain number (a unit would be ambiguous between the grid's and the flow's).
double length_or(const Table& t, std::string_view key, double fallback, bool positive) {
  const double v = t.number_or(key, fallback);
  if (t.has(key))
    t.expect(positive ? v > 0.0 : v >= 0.0, key,
             positive ? "a positive length (grid units)" : "a length >= 0 (grid units; 0: automatic)");
  return v;
}

// The presets are in inches: lengths scaled to grid units (a dimensional deck's grid_unit; inches in a
// non-dimensional one). A scale of 1 leaves the preset bit for bit.
void scale_lengths(StoreDescription& d, double s) {
  if (s == 1.0) return;
  grid::BodyProfile& p = d.body.profile;
  for (double* v : {&p.diameter, &p.nose_length, &p.ogive_radius, &p.cylinder_length, &p.boattail_length,
                    &p.base_diameter, &p.base_length, &d.body.wall_spacing, &d.body.outer_distance,
                    &d.body.surface_spacing, &d.interface_spacing, &d.background_spacing})
    *v *= s;
  for (auto& row : p.table) row = {row[0] * s, row[1] * s};
  d.cg = d.cg * s;
  if (!d.fins) return;
  grid::FinSetDescription& f = *d.fins;
  for (double* v : {&f.planform.root_chord, &f.planform.tip_chord, &f.planform.span, &f.root_le_x, &f.hinge_x,
                    &f.root_depth, &f.tip_cap, &f.outer_distance, &f.tip_extension, &f.wall_spacing})
    *v *= s;
}

// (x, r) points of a profile table: at least two rows of two numbers.
std::vector<std::array<double, 2>> profile_table(const Table& b) {
  const toml::node* n = b.node("table");
  const std::string expected =
      "an array of at least two [x, r] rows, e.g. [[0.0, 0.0], [2.0, 0.5], [6.0, 0.5]]";
  const toml::array* rows = n->as_array();
  if (!rows || rows->size() < 2)
    b.fail("table", fmt::format("found {}, expected {}", b.raw("table"), expected));
  std::vector<std::array<double, 2>> out;
  for (const toml::node& row : *rows) {
    const toml::array* r = row.as_array();
    if (!r || r->size() != 2 || !(*r)[0].is_number() || !(*r)[1].is_number())
      b.fail("table", fmt::format("found {}, expected {}", b.raw("table"), expected));
    const double x = (*r)[0].value<double>().value_or(0.0), rr = (*r)[1].value<double>().value_or(0.0);
    if (!std::isfinite(x) || !std::isfinite(rr))
      b.fail("table", fmt::format("found {}, expected finite numbers in {}", b.raw("table"), expected));
    out.push_back({x, rr});
  }
  return out;
}

std::vector<std::int64_t> cell_counts(const Table& t, std::string_view key, std::size_t n, std::int64_t lo,
                                      std::string_view what) {
  const std::vector<std::int64_t> c = t.integer_list(key);
  const std::string expected = fmt::format("{} cell counts [{}], each {} to {}", n, what, lo, max_cells);
  t.expect(c.size() == n, key, expected);
  for (const std::int64_t v : c) t.expect(v >= lo && v <= max_cells, key, expected);
  return c;
}

constexpr const char* shape_keys[] = {
    "nose",          "nose_length", "ogive_radius", "cylinder_length", "boattail_length",
    "base_diameter", "base",        "base_length"};

void read_body(const Table& b, grid::BodyOfRevolutionParams& p, bool from_preset) {
  grid::BodyProfile& pr = p.profile;
  if (b.has("table")) {
    for (const char* k : shape_keys)
      if (b.has(k))
        b.fail(k, fmt::format("found {} with a profile table, expected the table alone (it replaces the "
                              "shape keys)",
                              b.raw(k)));
    pr.table = profile_table(b);
    pr.diameter = 0.0;
    for (const auto& row : pr.table) pr.diameter = std::max(pr.diameter, 2.0 * row[1]);
  } else {
    if (!from_preset && !b.has("diameter"))
      b.fail("diameter", "a store without a preset needs the body's diameter (or a profile table)");
    if (b.has("diameter") || b.has("nose") || b.has("nose_length")) pr.table.clear();
    pr.diameter = length_or(b, "diameter", pr.diameter, true);
    pr.nose = b.choice_or("nose", pr.nose);
    pr.nose_length = length_or(b, "nose_length", pr.nose_length, pr.nose != grid::NoseShape::none);
    pr.ogive_radius = length_or(b, "ogive_radius", pr.ogive_radius, false);
    if (pr.nose == grid::NoseShape::secant_ogive)
      b.expect(pr.ogive_radius > 0.0, "ogive_radius", "a positive ogive radius for nose = \"secant_ogive\"");
    pr.cylinder_length = length_or(b, "cylinder_length", pr.cylinder_length, false);
    pr.boattail_length = length_or(b, "boattail_length", pr.boattail_length, false);
    pr.base_diameter = length_or(b, "base_diameter", pr.base_diameter, false);
    if (pr.boattail_length == 0.0 && !b.has("base_diameter")) pr.base_diameter = pr.diameter;
    b.expect(pr.base_diameter <= pr.diameter, "base_diameter",
             fmt::format("a base diameter at most the diameter {:.6g}", pr.diameter));
    pr.base = b.choice_or("base", pr.base);
    pr.base_length = length_or(b, "base_length", pr.base_length, false);
    if (pr.base == grid::BaseShape::rounded)
      b.expect(pr.base_length > 0.0, "base_length", "a positive length of the rounded base");
  }
  p.topology = b.choice_or("topology", p.topology);
  p.sector_quadrants = int(b.integer_in_or("sector_quadrants", 1, 4, p.sector_quadrants,
                                           "1 to 4 quadrant blocks (fewer: symmetry planes at the cuts)"));
  if (p.sector_quadrants < 4 && p.topology != grid::RevolutionTopology::quadrants)
    b.fail("sector_quadrants",
           fmt::format("found {}, expected 4 with topology = \"seam\" (a sector is made of quadrants)",
                       p.sector_quadrants));
  if (b.has("cells")) {
    const std::vector<std::int64_t> c = cell_counts(b, "cells", 3, 0, "along the meridian, radial, around");
    b.expect(c[0] >= 4 && c[2] >= 4, "cells",
             "cell counts [along the meridian, radial, around], at least 4 along and around (radial 0: from "
             "growth_ratio)");
    if (p.topology == grid::RevolutionTopology::quadrants)
      b.expect(c[2] % 4 == 0, "cells", "a number of cells around that is a multiple of 4 (four quadrants)");
    p.axial_cells = int(c[0]);
    p.radial_cells = int(c[1]);
    p.around_cells = int(c[2]);
  }
  p.wall_spacing = length_or(b, "wall_spacing", p.wall_spacing, false);
  p.growth_ratio = b.number_or("growth_ratio", p.growth_ratio);
  if (b.has("growth_ratio"))
    b.expect(p.growth_ratio > 1.0 && p.growth_ratio < 2.0, "growth_ratio", "a growth ratio 1 < g < 2");
  if (p.radial_cells == 0) {
    if (!(p.growth_ratio > 1.0))
      b.fail(b.has("cells") ? "cells" : "growth_ratio",
             "0 radial cells (from the growth ratio) need growth_ratio > 1 and wall_spacing > 0");
    b.expect(p.wall_spacing > 0.0, "wall_spacing",
             "a positive first spacing (0 radial cells grow from it by growth_ratio)");
  }
  p.outer_distance = length_or(b, "outer_distance", p.outer_distance, true);
  p.surface_spacing = length_or(b, "surface_spacing", p.surface_spacing, false);
  p.roll = b.quantity_or("roll", Dimension::angle, p.roll);
  b.expect(std::abs(p.roll) <= 2.0 * constants::pi, "roll", "a roll angle within +-360 deg");
}

std::vector<double> read_cant(const Table& f) {
  const toml::node* n = f.node("cant");
  if (n->is_array()) {
    std::vector<double> c = f.quantity_list("cant", Dimension::angle);
    f.expect(!c.empty(), "cant", "an angle (\"1 deg\") or one angle per fin");
    return c;
  }
  return {f.quantity("cant", Dimension::angle)};
}

// [store.fins] over `fins` (the preset's, or defaults when the store has none: then the planform is
// required).
void read_fins(const Table& f, grid::FinSetDescription& fs, bool from_preset) {
  if (!from_preset)
    for (const char* k : {"root_chord", "tip_chord", "span", "root_le_x"})
      if (!f.has(k))
        f.fail(k, fmt::format("fins on a store without a preset need {} (root_chord, tip_chord, span, "
                              "root_le_x)",
                              k));
  fs.count = int(f.integer_in_or("count", 1, 16, fs.count, "1 to 16 fins"));
  fs.arrangement = f.choice_or("arrangement", fs.arrangement);
  fs.roll_offset = f.quantity_or("roll_offset", Dimension::angle, fs.roll_offset);
  f.expect(std::abs(fs.roll_offset) <= 2.0 * constants::pi, "roll_offset", "a roll angle within +-360 deg");
  grid::FinPlanform& pl = fs.planform;
  pl.root_chord = length_or(f, "root_chord", pl.root_chord, true);
  pl.tip_chord = length_or(f, "tip_chord", pl.tip_chord, true);
  pl.span = length_or(f, "span", pl.span, true);
  pl.le_sweep = f.quantity_or("le_sweep", Dimension::angle, pl.le_sweep);
  f.expect(std::abs(pl.le_sweep) < 80.0 * constants::deg, "le_sweep", "a sweep angle within +-80 deg");
  fs.root_le_x = f.number_or("root_le_x", fs.root_le_x);
  if (from_preset || f.has("hinge_x"))
    fs.hinge_x = f.number_or("hinge_x", fs.hinge_x);
  else
    fs.hinge_x = fs.root_le_x + 0.5 * pl.root_chord;  // the root's mid-chord
  grid::FinSection& sec = fs.section;
  sec.shape = f.choice_or("section", sec.shape);
  sec.thickness = f.number_or("thickness", sec.thickness);
  f.expect(sec.thickness > 0.0 && sec.thickness < 0.5, "thickness", "a thickness ratio 0 < t/c < 0.5");
  sec.edges = f.choice_or("edges", sec.edges);
  sec.bevel = f.number_or("bevel", sec.bevel);
  f.expect(sec.bevel > 0.0 && sec.bevel < 0.5, "bevel", "a bevel length 0 < b < 0.5 of the chord");
  sec.naca = f.string_or("naca", sec.naca);
  if (f.has("naca")) {
    const bool digits = sec.naca.size() == 4 && std::all_of(sec.naca.begin(), sec.naca.end(),
                                                            [](char c) { return c >= '0' && c <= '9'; });
    f.expect(digits, "naca", "four digits of a NACA 4-digit section, e.g. \"0012\"");
  }
  const bool count_given = f.has("count");
  if (f.has("cant")) fs.cant = read_cant(f);
  for (const double c : fs.cant)
    f.expect(std::abs(c) <= 30.0 * constants::deg, "cant", "cant angles within +-30 deg");
  if (fs.cant.size() > 1 && int(fs.cant.size()) != fs.count)
    f.fail(f.has("cant") ? "cant" : (count_given ? "count" : "cant"),
           fmt::format("found {} cant angles for {} fins, expected one angle for every fin or one per fin",
                       fs.cant.size(), fs.count));
  fs.root_depth = length_or(f, "root_depth", fs.root_depth, false);
  fs.tip_cap = length_or(f, "tip_cap", fs.tip_cap, false);
  fs.outer_distance = length_or(f, "outer_distance", fs.outer_distance, false);
  fs.tip_extension = length_or(f, "tip_extension", fs.tip_extension, false);
  if (f.has("cells")) {
    const std::vector<std::int64_t> c =
        cell_counts(f, "cells", 4, 1, "around the section, normal, span, beyond the tip");
    f.expect(c[0] % 2 == 0 && c[0] >= 8, "cells", "an even number of cells around the section, at least 8");
    fs.chord_cells = int(c[0]);
    fs.normal_cells = int(c[1]);
    fs.span_cells = int(c[2]);
    fs.tip_cells = int(c[3]);
  }
  fs.wall_spacing = length_or(f, "wall_spacing", fs.wall_spacing, false);
}

// [store.background] into the sizing (its centre in grid units; the interface radius and the minimum
// spacing come from the grids, store_background).
grid::BackgroundSizing read_background(const Table& g, bool& centre_given) {
  grid::BackgroundSizing s;
  s.kind = g.choice_or("kind", s.kind);
  s.target_cells = g.integer_in_or("target_cells", 1000, max_target_cells, s.target_cells,
                                   fmt::format("1000 to {} cells", max_target_cells));
  s.far_field_lengths = g.number_or("far_field", s.far_field_lengths);
  g.expect(s.far_field_lengths > 0.0 && s.far_field_lengths <= 100.0, "far_field",
           "0 < far_field <= 100 store lengths beyond the core");
  s.fall_distance = length_or(g, "fall_distance", s.fall_distance, false);
  if (s.kind == grid::BackgroundKind::translating)
    g.expect(s.fall_distance > 0.0, "fall_distance",
             "a positive fall distance (grid units) for kind = \"translating\"");
  else if (g.has("fall_distance"))
    g.fail("fall_distance",
           fmt::format("found {}, expected no fall_distance with kind = \"pinned\" (the store "
                       "stays where it is)",
                       g.raw("fall_distance")));
  s.drift_distance = g.number_or("drift_distance", s.drift_distance);
  g.expect(s.drift_distance >= 0.0, "drift_distance", "a downstream drift >= 0 (grid units; 0: none)");
  if (s.kind != grid::BackgroundKind::translating && g.has("drift_distance"))
    g.fail("drift_distance",
           fmt::format("found {}, expected no drift_distance with kind = \"pinned\" (the store "
                       "stays where it is)",
                       g.raw("drift_distance")));
  s.stretch = g.number_or("stretch", s.stretch);
  g.expect(s.stretch >= 1.0 && s.stretch <= 1.5, "stretch", "a stretch ratio 1 <= s <= 1.5 per cell");
  centre_given = g.has("centre");
  s.centre = g.vec3_or("centre", Dimension::none, s.centre);
  return s;
}

// A key that is a table or `false`: true when the table is wanted, false for `key = false`.
bool table_or_false(const Table& s, std::string_view key, std::string_view what) {
  const toml::node* n = s.node(key);
  if (!n || n->is_table()) return true;
  if (!n->is_boolean() || s.boolean(key))
    s.fail(key,
           fmt::format("found {}, expected false (no {}) or a [{}] table", s.raw(key), what, s.path(key)));
  return false;
}

struct ReadStore {
  coupling::StoreConfig config;
  std::optional<Table> background;
  bool centre_given = false;
};

ReadStore read_store(const Table& s, const FlowUnits& units) {
  ReadStore out;
  StoreDescription& d = out.config.description;
  d.name = s.file_name_part("name");
  if (d.name.find('.') != std::string::npos)
    s.fail("name",
           fmt::format("found {}, expected a name without '.' (its blocks are named \"{}.fin1\", ...)",
                       s.raw("name"), d.name.substr(0, d.name.find('.'))));
  const grid::GridResolution resolution = s.choice_or("resolution", grid::GridResolution::coarse);
  const bool preset = s.has("preset");
  if (preset) {
    const std::string name = s.string("preset");
    const double cant = s.quantity_or("cant", Dimension::angle, 0.0);
    if (s.has("cant")) {
      if (name != "mk84")
        s.fail("cant",
               fmt::format("found {} with preset \"{}\", expected cant only with preset \"mk84\" (its "
                           "fins 1 and 3), or [store.fins] cant for any store",
                           s.raw("cant"), name));
      s.expect(std::abs(cant) <= 30.0 * constants::deg, "cant", "a cant angle within +-30 deg");
    }
    std::optional<StoreDescription> p = grid::store_preset(name, resolution, cant);
    if (!p)
      s.fail("preset",
             fmt::format("found \"{}\", expected one of {}", name, quoted(grid::store_preset_names())));
    const std::string own_name = d.name;
    d = std::move(*p);
    d.name = own_name;
    scale_lengths(d, units.scales.dimensional ? inch / units.grid_unit : 1.0);
  } else {
    if (s.has("cant"))
      s.fail("cant", fmt::format("found {} without a preset, expected cant only with preset \"mk84\", or "
                                 "[store.fins] cant for any store",
                                 s.raw("cant")));
    if (!s.has("body"))
      s.fail("body",
             "a store without a preset needs a [store.body] table (its profile), or preset = \"mk84\" "
             "or \"generic_store\"");
    d.fins.reset();
  }
  d.resolution = resolution;

  const std::optional<Table> body = s.optional_table("body");
  if (body) read_body(*body, d.body, preset);

  if (!table_or_false(s, "fins", "fins")) {
    d.fins.reset();
  } else if (const std::optional<Table> f = s.optional_table("fins")) {
    const bool from_preset = d.fins.has_value();
    if (!d.fins) d.fins = grid::FinSetDescription{};
    read_fins(*f, *d.fins, from_preset);
  }

  if (!table_or_false(s, "interface", "interface mesh")) {
    d.interface_mesh = false;
  } else if (const std::optional<Table> i = s.optional_table("interface")) {
    d.interface_mesh = true;
    d.interface_spacing = length_or(*i, "spacing", d.interface_spacing, false);
  }
  // The body's outer boundary: inside the interface mesh (overset), or on its own.
  d.body.outer_role = d.interface_mesh ? grid::FaceRole::overset : grid::FaceRole::farfield;
  if (body && body->has("outer")) {
    const std::string o = body->string("outer");
    if (o != "overset" && o != "farfield")
      body->fail("outer", fmt::format("found \"{}\", expected one of \"overset\", \"farfield\"", o));
    if (o == "farfield" && d.interface_mesh)
      body->fail("outer",
                 "found \"farfield\" with an interface mesh, expected \"overset\" (the body grid "
                 "receives from the interface mesh), or interface = false in [[store]]");
    d.body.outer_role = o == "overset" ? grid::FaceRole::overset : grid::FaceRole::farfield;
  }

  const grid::BodyProfile& pr = d.body.profile;
  const double mid = 0.5 * (grid::profile_start(pr) + grid::profile_end(pr));
  d.cg = s.vec3_or("cg", Dimension::none, preset ? d.cg : Vec3{mid, 0.0, 0.0});

  if (const std::optional<Table> g = s.optional_table("background")) {
    out.config.background = read_background(*g, out.centre_given);
    if (!out.centre_given) out.config.background->centre = d.cg;
    out.background = g;
  }
  return out;
}

flow::BcKind bc_of(grid::FaceRole r) {
  switch (r) {
    case grid::FaceRole::wall:
      return flow::BcKind::tangent_wall;
    case grid::FaceRole::polar_axis:
      return flow::BcKind::polar_axis;
    case grid::FaceRole::overset:
      return flow::BcKind::overset;
    case grid::FaceRole::farfield:
      return flow::BcKind::farfield;
    case grid::FaceRole::symmetry:
      return flow::BcKind::symmetry;
    case grid::FaceRole::joined:
      break;
  }
  return flow::BcKind::farfield;  // not reached: joined faces get no region
}

void add_block(const Table& s, int store, int store_block, const grid::GeneratedBlock& g,
               coupling::FlowConfig& cfg, std::vector<BlockTables>& tables) {
  coupling::FlowBlockConfig bc;
  bc.source = coupling::BlockSource::store;
  bc.store = store;
  bc.store_block = store_block;
  bc.boundaries = store_block_regions(g);
  BlockTables t{s, std::vector<Table>(bc.boundaries.size(), s), std::nullopt, g.grid.name(), g.grid};
  t.cells = g.grid.cells();
  cfg.blocks.push_back(std::move(bc));
  tables.push_back(std::move(t));
}

void check_names(const Table& s, const std::string& store, const grid::StoreGrids& grids,
                 const std::vector<BlockTables>& tables, bool background) {
  std::vector<std::string> names;
  for (const grid::GeneratedBlock& b : grids.blocks) names.push_back(b.grid.name());
  if (background) names.push_back(store + ".background");
  for (const std::string& n : names)
    for (std::size_t k = 0; k < tables.size(); ++k)
      if (tables[k].name == n || tables[k].name == store)
        s.fail("name",
               fmt::format("found \"{}\", whose block \"{}\" has the name of block {} '{}' ({}): expected "
                           "block names no other block has",
                           store, n, k + 1, tables[k].name, file_line(tables[k].block)));
}

}  // namespace

std::vector<flow::BoundaryRegion> store_block_regions(const grid::GeneratedBlock& b) {
  std::vector<flow::BoundaryRegion> out;
  for (const grid::FaceRegion& f : b.faces) {
    if (f.role == grid::FaceRole::joined) continue;
    flow::BoundaryRegion r;
    r.kind = bc_of(f.role);
    r.side = f.side;
    r.cells = f.cells;
    out.push_back(r);
  }
  return out;
}

std::vector<StoreTables> parse_stores(const Table& root, const FlowUnits& units, coupling::FlowConfig& cfg,
                                      std::vector<BlockTables>& tables) {
  std::vector<StoreTables> out;
  for (const Table& s : root.tables("store")) {
    ReadStore r = read_store(s, units);
    const std::string name = r.config.description.name;
    StoreTables st{s, r.background, {}, int(cfg.blocks.size()), -1, r.centre_given};
    try {
      st.grids = grid::make_store_grids(r.config.description, st.first_block);
    } catch (const InputError& e) {
      // The generator's message names the store already, or a block of it.
      const std::string what = e.what();
      if (what.find(fmt::format("store '{}'", name)) != std::string::npos ||
          what.find(fmt::format("'{}.", name)) != std::string::npos)
        throw InputError(fmt::format("{}: {}", s.where(), what));
      store_error(s, name, what);
    }
    check_names(s, name, st.grids, tables, r.config.background.has_value());
    const int store = int(cfg.stores.size());
    for (std::size_t i = 0; i < st.grids.blocks.size(); ++i)
      add_block(s, store, int(i), st.grids.blocks[i], cfg, tables);
    if (r.config.background) {
      // Its grid comes with the bodies (finish_store_backgrounds); its name and place now.
      st.background_block = int(cfg.blocks.size());
      coupling::FlowBlockConfig bc;
      bc.source = coupling::BlockSource::store;
      bc.store = store;
      bc.store_block = int(st.grids.blocks.size());
      BlockTables t{*r.background, {}, std::nullopt, name + ".background", std::nullopt};
      cfg.blocks.push_back(std::move(bc));
      tables.push_back(std::move(t));
    }
    cfg.stores.push_back(std::move(r.config));
    out.push_back(std::move(st));
  }
  return out;
}

void check_store_faces(const Table& root, const std::vector<StoreTables>& stores,
                       const coupling::FlowConfig& cfg) {
  const bool overset = root.has("overset");
  for (std::size_t s = 0; s < stores.size(); ++s) {
    const StoreTables& st = stores[s];
    const std::string& name = cfg.stores[s].description.name;
    for (const grid::GeneratedBlock& b : st.grids.blocks)
      for (const grid::FaceRegion& f : b.faces) {
        if (f.role == grid::FaceRole::overset && !overset)
          store_error(st.table, name,
                      fmt::format("block '{}' has an overset boundary (face {}) in a deck without [overset]: "
                                  "a store's grids overlap (body, fins, interface mesh), which needs an "
                                  "[overset] table (see docs/overset.md)",
                                  b.grid.name(), flow::to_string(f.side)));
        if (f.role == grid::FaceRole::joined && !cfg.connectivity.automatic)
          store_error(st.table, name,
                      fmt::format("block '{}' has faces that meet others (face {}: a quadrant cut, seam or "
                                  "slit), which only automatic interface detection joins: expected "
                                  "[connectivity] automatic = true (the default)",
                                  b.grid.name(), flow::to_string(f.side)));
      }
  }
}

void finish_store_backgrounds(std::vector<StoreTables>& stores, coupling::FlowConfig& cfg,
                              std::vector<BlockTables>& tables) {
  for (std::size_t s = 0; s < stores.size(); ++s) {
    StoreTables& st = stores[s];
    if (st.background_block < 0) continue;
    coupling::StoreConfig& sc = cfg.stores[s];
    if (!st.centre_given) {
      // The CG where the store's body holds it at t = 0 (grid units; the poses are in flow units).
      const std::vector<int> body = coupling::body_of_blocks(cfg.bodies, cfg.blocks.size());
      const int b = body[std::size_t(st.first_block)];
      if (b >= 0) {
        const coupling::FrameState fs = coupling::frame_state(cfg.frame, cfg.bodies, 0.0);
        sc.background->centre =
            fs.in_c[std::size_t(b)].pose.apply(sc.description.cg * cfg.grid_scale) / cfg.grid_scale;
      }
    }
    std::optional<coupling::SizedBackground> sized;
    try {
      sized = coupling::store_background(sc, st.grids, st.background_block);
    } catch (const InputError& e) {
      st.background_table->fail("kind", e.what());
    }
    sc.background_core = sized->core;
    grid::GeneratedBlock& g = sized->block;
    coupling::FlowBlockConfig& bc = cfg.blocks[std::size_t(st.background_block)];
    bc.boundaries = store_block_regions(g);
    BlockTables& t = tables[std::size_t(st.background_block)];
    t.boundaries.assign(bc.boundaries.size(), *st.background_table);
    t.cells = g.grid.cells();
    t.grid = std::move(g.grid);
  }
}

}  // namespace freeflight::deck
