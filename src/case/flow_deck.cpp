#include "case/flow_deck.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "case/body_deck.hpp"
#include "case/flow_block_checks.hpp"
#include "case/flow_units.hpp"
#include "case/interface_deck.hpp"
#include "case/overset_deck.hpp"
#include "case/quality_deck.hpp"
#include "case/store_deck.hpp"
#include "core/constants.hpp"
#include "coupling/cgns_boundary_kinds.hpp"
#include "grid/cgns_grid.hpp"
#include "grid/plot3d.hpp"

namespace freeflight::deck {

namespace {

using coupling::BlockSource;
using flow::BcKind;
using flow::Side;

std::optional<Side> side_named(std::string_view s) { return value_named<Side>(s); }

// Cells per direction, bounded before they are narrowed to int (4294967336 once ran as 40 cells). A
// million per direction is far beyond any block that fits in memory (the memory check refuses the
// rest with an estimate).
constexpr std::int64_t max_cells_per_direction = 1'000'000;

std::array<int, 3> cells_of(const Table& b, std::string_view key) {
  const std::vector<std::int64_t> c = b.integer_list(key);
  b.expect(c.size() == 3, key, "three positive cell counts [ni, nj, nk]");
  for (const std::int64_t n : c)
    b.expect(n >= 1 && n <= max_cells_per_direction, key,
             fmt::format("three cell counts [ni, nj, nk], each 1 to {}", max_cells_per_direction));
  return {int(c[0]), int(c[1]), int(c[2])};
}

// Steps of a run: 10^8 steps of even the smallest block take years; more is a slip (a time step or a
// count that implies 10^302 steps was accepted).
constexpr std::int64_t max_steps = 100'000'000;

// Angles far outside physical sense are a unit slip (degrees written as radians): a flow direction
// needs |alpha| <= 180 deg and |beta| <= 90 deg.
constexpr double max_alpha = 180.0 * constants::deg, max_beta = 90.0 * constants::deg;

grid::Clustering clustering_of(const Table& b, std::string_view key, int cells) {
  const double s = b.number_or(key, 0.0);
  b.expect(s >= 0.0 && s * cells < 1.0, key, "a first-cell spacing fraction 0 <= s < 1 / cells (0: uniform)");
  if (s == 0.0) return {};
  return {grid::ClusterEnd::low, s};
}

// The corners of a box-like generator: lo and hi, hi above lo in every direction.
void read_corners(const Table& b, Vec3& lo, Vec3& hi) {
  lo = b.vec3_or("lo", Dimension::none, lo);
  hi = b.vec3_or("hi", Dimension::none, hi);
  b.expect(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z, "hi", "a corner above lo in x, y and z");
}

Vec3 unit_axis(const Table& t, std::string_view key) {
  const Vec3 a = t.vec3(key, Dimension::none);
  t.expect(norm(a) > 0.0, key, "a non-zero axis vector");
  return normalized(a);
}

// A wall spacing for a radial direction of `cells` cells: a fraction of the radial extent, 0 (uniform) or
// below the uniform spacing 1 / cells (a geometric growth away from the wall).
double wall_spacing_of(const Table& b, int cells) {
  const double s = b.number_or("wall_spacing", 0.0);
  b.expect(
      s >= 0.0 && s * cells < 1.0, "wall_spacing",
      fmt::format("a first-cell spacing fraction 0 <= s < 1 / {} (the radial cells; 0: uniform)", cells));
  return s;
}

// The radii of a body-fitted generator: radius > 0, outer_radius > radius.
void read_radii(const Table& b, double& radius, double& outer_radius) {
  radius = b.number_or("radius", radius);
  b.expect(radius > 0.0, "radius", "a positive radius of the body");
  outer_radius = b.number_or("outer_radius", outer_radius);
  b.expect(outer_radius > radius, "outer_radius",
           fmt::format("a far-field radius above radius = {:.6g}", radius));
}

// One block of an O-grid around a cylinder: the cells of the whole O-grid, cut into `blocks` around.
std::array<int, 3> read_cylinder(const Table& b, grid::CylinderOGridParams& p) {
  read_radii(b, p.radius, p.outer_radius);
  p.span = b.number_or("span", p.span);
  b.expect(p.span > 0.0, "span", "a positive length");
  p.cells = cells_of(b, "cells");
  b.expect(p.cells[0] >= 3, "cells", "cells [around, radial, span] of the whole O-grid, at least 3 around");
  p.blocks = int(b.integer_in_or("blocks", 1, p.cells[0], 1,
                                 fmt::format("1 to {} blocks around (the cells around)", p.cells[0])));
  b.expect(p.cells[0] % p.blocks == 0, "blocks",
           fmt::format("a number of blocks that divides the {} cells around (cells[0])", p.cells[0]));
  if (p.blocks > 1 && !b.has("block"))
    b.fail("block",
           fmt::format("an O-grid of {} blocks needs block = 1 to {}: which of them this [[block]] is",
                       p.blocks, p.blocks));
  p.block = int(b.integer_in_or("block", 1, p.blocks, 1,
                                fmt::format("the 1-based block of the O-grid, 1 to {}", p.blocks))) -
            1;
  p.wall_spacing = wall_spacing_of(b, p.cells[1]);
  return {p.cells[0] / p.blocks, p.cells[1], p.cells[2]};
}

std::array<int, 3> read_sphere(const Table& b, grid::SphereParams& p) {
  read_radii(b, p.radius, p.outer_radius);
  p.cells = cells_of(b, "cells");
  // One polar cell would put all its vertices on the axis, two azimuthal cells all in one plane.
  b.expect(p.cells[1] >= 2 && p.cells[2] >= 3, "cells",
           "cells [radial, polar, azimuthal], at least 2 polar and 3 azimuthal");
  p.wall_spacing = wall_spacing_of(b, p.cells[0]);
  return p.cells;
}

// Two [[block]] entries of the same O-grid that build the same block would overlap.
bool same_ogrid_block(const grid::CylinderOGridParams& a, const grid::CylinderOGridParams& b) {
  return a.radius == b.radius && a.outer_radius == b.outer_radius && a.span == b.span && a.cells == b.cells &&
         a.blocks == b.blocks && a.block == b.block && a.wall_spacing == b.wall_spacing;
}

}  // namespace

flow::BoundaryRegion parse_region(const Table& t, std::string_view key, std::string_view range,
                                  std::string_view face, std::array<int, 3> cells, flow::BcKind kind) {
  flow::BoundaryRegion r;
  r.kind = kind;
  r.cells = IndexBox{{0, 0, 0}, cells};
  std::optional<Side> side;
  if (!face.empty()) {
    side = side_named(face);
    if (!side)
      t.fail("face", fmt::format("found \"{}\", expected one of imin, imax, jmin, jmax, kmin, kmax", face));
  }
  if (range.empty()) {
    if (!side) t.fail(key, "a boundary needs a range \"(i1,j1,k1) (i2,j2,k2)\" or a face");
    r.side = *side;
    return r;
  }
  // Parse "(a,b,c) (d,e,f)"; -1 stands for '*'.
  std::array<std::array<int, 3>, 2> v{};
  std::size_t p = 0;
  auto skip = [&] {
    while (p < range.size() && std::isspace(static_cast<unsigned char>(range[p]))) ++p;
  };
  auto bad = [&]() {
    t.fail(key,
           fmt::format("found \"{}\", expected a region \"(i1,j1,k1) (i2,j2,k2)\" of 1-based cell indices "
                       "or *",
                       range));
  };
  for (int c = 0; c < 2; ++c) {
    skip();
    if (p >= range.size() || range[p] != '(') bad();
    ++p;
    for (int d = 0; d < 3; ++d) {
      skip();
      if (p < range.size() && range[p] == '*') {
        v[c][d] = -1;
        ++p;
      } else {
        int n = 0, digits = 0;
        while (p < range.size() && std::isdigit(static_cast<unsigned char>(range[p]))) {
          n = n * 10 + (range[p] - '0');
          ++p;
          ++digits;
        }
        if (digits == 0 || digits > 8) bad();
        v[c][d] = n;
      }
      skip();
      if (p >= range.size() || range[p] != (d < 2 ? ',' : ')')) bad();
      ++p;
    }
  }
  skip();
  if (p != range.size()) bad();
  std::array<int, 3> lo{}, hi{};
  for (int d = 0; d < 3; ++d) {
    lo[d] = v[0][d] == -1 ? cells[d] : v[0][d];
    hi[d] = v[1][d] == -1 ? cells[d] : v[1][d];
    if (lo[d] < 1 || hi[d] > cells[d] || lo[d] > hi[d])
      t.fail(key, fmt::format("found \"{}\": index {} runs {}..{}, outside 1..{} (or reversed)", range,
                              "ijk"[d], lo[d], hi[d], cells[d]));
  }
  if (!side) {
    std::vector<Side> candidates;
    for (int d = 0; d < 3; ++d) {
      if (lo[d] != hi[d]) continue;
      if (lo[d] == 1) candidates.push_back(static_cast<Side>(2 * d));
      if (lo[d] == cells[d]) candidates.push_back(static_cast<Side>(2 * d + 1));
    }
    if (candidates.size() != 1)
      t.fail(key,
             fmt::format("found \"{}\": {} block faces fit this region; add face = \"imin\" ... \"kmax\"",
                         range, candidates.empty() ? "no" : "several"));
    side = candidates[0];
  } else {
    const int d = flow::side_dir(*side);
    const int want = flow::side_is_high(*side) ? cells[d] : 1;
    if (lo[d] != want || hi[d] != want)
      t.fail(key, fmt::format("found \"{}\": on face {} index {} must be {}", range, face, "ijk"[d], want));
  }
  r.side = *side;
  for (int d = 0; d < 3; ++d) {
    r.cells.lo[d] = lo[d] - 1;
    r.cells.hi[d] = hi[d];
  }
  return r;
}

coupling::FlowConfig parse_flow_case(const Table& root, const FlowDeckOptions& options) {
  coupling::FlowConfig cfg;
  if (const auto c = root.optional_table("case")) cfg.title = c->string_or("name", "flow");

  const Table fs = root.table("freestream");
  // Dimensional or not (Mach + altitude, or Mach + pressure + temperature, with [reference]): every
  // time, speed, rate and length below is read through `units` into flow units.
  const FlowUnits units = parse_flow_units(root);
  // A free flight has masses and gravity: its flow needs SI scales.
  if (options.free_flight && !units.scales.dimensional)
    fs.fail("altitude",
            "missing: a free-flight deck must be dimensional: give [freestream] altitude (or pressure and "
            "temperature) and a [reference] table with length and grid_unit");
  cfg.scales = units.scales;
  cfg.grid_scale = units.grid_scale();
  cfg.freestream.mach = fs.number("mach");
  fs.expect(cfg.freestream.mach >= 0.0 && cfg.freestream.mach < 50.0, "mach", "a Mach number 0 < M < 50");
  cfg.freestream.alpha = fs.quantity_or("alpha", Dimension::angle, 0.0);
  cfg.freestream.beta = fs.quantity_or("beta", Dimension::angle, 0.0);
  fs.expect(std::abs(cfg.freestream.alpha) <= max_alpha, "alpha", "an angle of attack within +-180 deg");
  fs.expect(std::abs(cfg.freestream.beta) <= max_beta, "beta", "a sideslip within +-90 deg");
  cfg.freestream.gamma = fs.number_or("gamma", constants::gamma_air);
  fs.expect(cfg.freestream.gamma > 1.0 && cfg.freestream.gamma < 2.0, "gamma",
            "a ratio of specific heats 1 < gamma < 2");

  const std::vector<Table> blocks = root.tables("block");
  if (blocks.empty() && !root.has("store"))
    root.fail("block", "a flow case needs at least one [[block]] (or a generated [[store]])");
  std::vector<BlockTables> block_tables;  // for the checks that need the grids, after the whole deck
  std::map<std::filesystem::path, std::vector<grid::StructuredBlock>> grid_files;  // read so far, by path
  std::map<std::filesystem::path, grid::CgnsGrid> cgns_files;                      // likewise
  std::vector<flow::BoundaryRegion> cgns_regions;  // the current CGNS zone's patches
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const Table& b = blocks[bi];
    coupling::FlowBlockConfig bc;
    const std::string name = b.string_or("name", fmt::format("block{}", bi + 1));
    BlockTables tables{b, {}, std::nullopt, name, std::nullopt};
    bc.source = b.choice<BlockSource>("generator");
    std::array<int, 3> cells{1, 1, 1};
    switch (bc.source) {
      case BlockSource::ramp: {
        grid::RampParams& p = bc.ramp;
        p.name = name;
        p.index = int(bi);
        p.cells = cells = cells_of(b, "cells");
        p.upstream_length = b.number_or("upstream_length", p.upstream_length);
        p.ramp_length = b.number_or("ramp_length", p.ramp_length);
        p.angle = b.quantity_or("angle", Dimension::angle, p.angle);
        p.height = b.number_or("height", p.height);
        p.span = b.number_or("span", p.span);
        p.upstream_cells = int(b.integer_in_or("upstream_cells", 0, cells[0] - 1, 0,
                                               fmt::format("0 (in proportion) to {} cells ahead of the "
                                                           "corner, of the {} cells in i",
                                                           cells[0] - 1, cells[0])));
        p.wall_clustering = clustering_of(b, "wall_spacing", cells[1]);
        b.expect(p.upstream_length > 0, "upstream_length", "a positive length");
        b.expect(p.ramp_length > 0, "ramp_length", "a positive length");
        b.expect(p.height > 0, "height", "a positive length");
        b.expect(p.span > 0, "span", "a positive length");
        // The generator's limits (grid/generators.hpp), checked here to name the key.
        b.expect(std::abs(p.angle) < 80.0 * constants::deg, "angle", "a ramp angle between -80 and 80 deg");
        b.expect(p.ramp_length * std::tan(p.angle) < p.height, b.has("angle") ? "angle" : "height",
                 fmt::format("a ramp that stays below the top: it rises to y = {:.6g}, above height = {:.6g}",
                             p.ramp_length * std::tan(p.angle), p.height));
        break;
      }
      case BlockSource::box: {
        grid::BoxParams& p = bc.box;
        p.name = name;
        p.index = int(bi);
        p.cells = cells = cells_of(b, "cells");
        read_corners(b, p.lo, p.hi);
        break;
      }
      case BlockSource::wavy_box: {
        grid::WavyBoxParams& p = bc.wavy;
        p.name = name;
        p.index = int(bi);
        p.cells = cells = cells_of(b, "cells");
        read_corners(b, p.lo, p.hi);
        p.amplitude = b.number_or("amplitude", p.amplitude);
        p.stretching = b.number_or("stretching", p.stretching);
        p.shear = b.number_or("shear", p.shear);
        break;
      }
      case BlockSource::cylinder_ogrid: {
        bc.cylinder.name = name;
        bc.cylinder.index = int(bi);
        cells = read_cylinder(b, bc.cylinder);
        for (std::size_t e = 0; e < bi; ++e)
          if (cfg.blocks[e].source == BlockSource::cylinder_ogrid &&
              same_ogrid_block(cfg.blocks[e].cylinder, bc.cylinder))
            b.fail("block", fmt::format("found {}, which block {} '{}' already builds from the same O-grid",
                                        bc.cylinder.block + 1, e + 1, block_tables[e].name));
        break;
      }
      case BlockSource::store:
        b.fail("generator", "found \"store\": a store's blocks come from a [[store]] table, not a [[block]]");
      case BlockSource::sphere:
        bc.sphere.name = name;
        bc.sphere.index = int(bi);
        cells = read_sphere(b, bc.sphere);
        break;
      case BlockSource::cgns: {
        bc.cgns_file = b.file_path("file");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(bc.cgns_file, ec))
          b.fail("file",
                 fmt::format("found {}, expected a CGNS file (relative to the deck): there is no file {}",
                             b.raw("file"), bc.cgns_file.string()));
        std::string zone_name;
        if (b.has("zone")) {
          const Table::NameOrNumber z = b.name_or_number("zone", "a zone");
          if (z.name.empty()) {
            b.expect(z.number >= 1 && z.number <= 1'000'000, "zone", "a 1-based zone number or a zone name");
            bc.cgns_zone = int(z.number);
          } else {
            zone_name = z.name;
          }
        }
        auto file = cgns_files.find(bc.cgns_file);
        if (file == cgns_files.end())
          file = cgns_files.emplace(bc.cgns_file, grid::read_cgns_grid(bc.cgns_file)).first;
        const grid::CgnsGrid& g = file->second;
        if (!zone_name.empty()) {
          std::string names;
          for (std::size_t z = 0; z < g.blocks.size(); ++z) {
            if (g.blocks[z].name() == zone_name) bc.cgns_zone = int(z) + 1;
            names += fmt::format("{}\"{}\"", z ? ", " : "", g.blocks[z].name());
          }
          if (bc.cgns_zone < 1 || g.blocks[std::size_t(bc.cgns_zone - 1)].name() != zone_name)
            b.fail("zone",
                   fmt::format("found \"{}\", expected one of the file's zones: {}", zone_name, names));
        }
        if (bc.cgns_zone > int(g.blocks.size()))
          b.fail("zone",
                 fmt::format("found {}, the file has {} structured zone(s)", bc.cgns_zone, g.blocks.size()));
        cells = g.blocks[std::size_t(bc.cgns_zone - 1)].cells();
        tables.grid = g.blocks[std::size_t(bc.cgns_zone - 1)];
        // The file's patches, unless the deck gives regions of its own on a face (read below): the
        // deck's [block.cgns_families] table maps a family or BC name to a kind.
        std::map<std::string, BcKind> overrides;
        if (const auto fam = b.optional_table("cgns_families"))
          for (const std::string& key : fam->keys()) {
            const std::optional<BcKind> k = value_named<BcKind>(fam->string(key));
            if (!k)
              fam->fail(key, fmt::format("found \"{}\", expected a boundary kind (tangent_wall, farfield, "
                                         "supersonic_inflow, extrapolation, symmetry, polar_axis, overset)",
                                         fam->string(key)));
            overrides[key] = *k;
          }
        try {
          cgns_regions =
              coupling::cgns_boundary_regions(g, bc.cgns_zone - 1, overrides, bc.cgns_file.string());
        } catch (const InputError& e) {
          b.fail("file", e.what());
        }
        break;
      }
      case BlockSource::plot3d: {
        bc.plot3d_file = b.file_path("file");
        bc.plot3d_block = int(b.integer_in_or("block_number", 1, 1'000'000, 1, "a 1-based block number"));
        // The grid size is needed for the boundary ranges: read it now (InputError names the file).
        // A file that many blocks name is read once.
        auto file = grid_files.find(bc.plot3d_file);
        if (file == grid_files.end())
          file = grid_files.emplace(bc.plot3d_file, grid::read_plot3d_grid(bc.plot3d_file)).first;
        const std::vector<grid::StructuredBlock>& g = file->second;
        if (bc.plot3d_block > int(g.size()))
          b.fail("block_number",
                 fmt::format("found {}, the file has {} block(s)", bc.plot3d_block, g.size()));
        cells = g[std::size_t(bc.plot3d_block - 1)].cells();
        tables.grid = g[std::size_t(bc.plot3d_block - 1)];
        break;
      }
    }

    tables.cells = cells;
    for (const Table& bt : b.tables("boundary")) {
      const BcKind kind = bt.choice<BcKind>("kind");
      const std::string range = bt.string_or("range", "");
      const std::string face = bt.string_or("face", "");
      bc.boundaries.push_back(parse_region(bt, "range", range, face, cells, kind));
      tables.boundaries.push_back(bt);
    }
    // A CGNS zone's patches on the faces the deck leaves alone (a deck region on a face replaces them;
    // the file's own patches never do: a face may carry several).
    const auto deck_regions = bc.boundaries.end() - bc.boundaries.begin();
    for (const flow::BoundaryRegion& r : cgns_regions) {
      const bool replaced = std::any_of(bc.boundaries.begin(), bc.boundaries.begin() + deck_regions,
                                        [&](const flow::BoundaryRegion& d) { return d.side == r.side; });
      if (replaced) continue;
      bc.boundaries.push_back(r);
      tables.boundaries.push_back(b);  // located at the [[block]] that named the file
    }
    cgns_regions.clear();
    // A block may have no condition at all (every face joined to others): the coverage check decides.

    tables.motion = b.optional_table("motion");
    if (const auto& m = tables.motion) {
      bc.motion.velocity = units.velocity_or(*m, "velocity", Vec3{});
      // Grid speeds are Mach numbers: above the free stream's own limit is a unit slip (m/s written).
      m->expect(norm(bc.motion.velocity) < 50.0, "velocity",
                units.scales.dimensional
                    ? fmt::format("a grid speed below Mach 50 ({:.6g} m/s)", 50.0 * units.scales.velocity())
                    : std::string("a grid speed below Mach 50 (speeds here are Mach numbers, not m/s)"));
      const double rate = units.rate_or(*m, "rate", 0.0);
      if (rate != 0.0) {
        bc.motion.omega = rate * unit_axis(*m, "axis");
        bc.motion.point = units.point_or(*m, "point", Vec3{});
      }
    }
    cfg.blocks.push_back(std::move(bc));
    block_tables.push_back(std::move(tables));
  }

  // Generated stores: their blocks after the deck's own, boundary conditions from the face roles.
  std::vector<StoreTables> store_tables = parse_stores(root, units, cfg, block_tables);

  const std::vector<Table> interface_tables = parse_connectivity(root, block_tables, cfg.connectivity);
  check_store_faces(root, store_tables, cfg);

  if (const auto n = root.optional_table("numerics")) {
    cfg.numerics.scheme = n->choice_or("scheme", flow::Scheme::roe);
    cfg.numerics.limiter = n->choice_or("limiter", flow::Limiter::van_albada);
    cfg.numerics.smoother = n->choice_or("smoother", flow::Smoother::lexicographic);
    cfg.numerics.two_dimensional = n->boolean_or("two_dimensional", cfg.numerics.two_dimensional);
    cfg.numerics.flux.positivity_fallback =
        n->boolean_or("positivity_fallback", cfg.numerics.flux.positivity_fallback);
    cfg.numerics.flux.entropy_fix = n->number_or("entropy_fix", 0.1);
    n->expect(cfg.numerics.flux.entropy_fix >= 0.0 && cfg.numerics.flux.entropy_fix < 1.0, "entropy_fix",
              "a fraction 0 <= fix < 1 of the sound speed");
    // A step control (flow/time_stepper.hpp), as the reuse below: [time]'s schedule may change it.
    double& limit = cfg.time.controls.update_limit;
    limit = n->number_or("update_limit", limit);
    n->expect(limit >= 0.0 && limit < 1.0, "update_limit",
              "a fraction 0 <= f < 1 of a cell's density and pressure one update may take away (0: off)");
    // Implicit operator reuse (flow/operator_reuse.hpp): kept with the step controls, which carry it into
    // every step; [time] below sets the other controls one by one and leaves it as it is.
    flow::OperatorReusePolicy& reuse = cfg.time.controls.reuse;
    reuse.rebuild_every = int(n->integer_in_or("operator_rebuild_every", 1, 1000000, 1,
                                               "1 (every sub-iteration builds) to 1000000 sub-iterations"));
    reuse.rebuild_on_stall = n->number_or("operator_rebuild_on_stall", 0.0);
    n->expect(reuse.rebuild_on_stall >= 0.0 && reuse.rebuild_on_stall <= 10.0, "operator_rebuild_on_stall",
              "a ratio 0 <= r <= 10 of one residual norm to the last (0: no stall rule)");
    if (n->has("operator_rebuild_on_stall") && reuse.rebuild_every == 1)
      n->fail("operator_rebuild_on_stall",
              "no stall rule without operator_rebuild_every > 1: every sub-iteration builds already");
  }

  const Table t = root.table("time");
  cfg.time.integrator =
      t.choice_or("integrator", options.free_flight ? flow::Integrator::bdf2 : flow::Integrator::steady);
  // The coupled step is second order in time (BDF2 with its Newton sub-iterations); a steady run would
  // freeze the grids the store moves.
  if (options.free_flight && cfg.time.integrator != flow::Integrator::bdf2)
    t.fail("integrator", fmt::format("found {}, expected \"bdf2\" (the default) in a free-flight deck",
                                     t.raw("integrator")));
  cfg.time.steps = t.integer_in("steps", 1, max_steps, fmt::format("1 to {} steps", max_steps));
  flow::StepControls& c = cfg.time.controls;
  const bool steady = cfg.time.integrator == flow::Integrator::steady;
  c.cfl = t.number_or("cfl", 5.0);
  t.expect(c.cfl > 0.0, "cfl", "a positive CFL number");
  flow::CflSettings& a = cfg.time.cfl_control;  // automatic CFL control (steady runs)
  a.enabled = t.boolean_or("cfl_adapt", true) && steady;
  a.growth = t.number_or("cfl_growth", a.growth);
  t.expect(a.growth >= 1.0 && a.growth <= 10.0, "cfl_growth", "a growth factor 1 <= f <= 10");
  a.cut = t.number_or("cfl_cut", a.cut);
  t.expect(a.cut > 0.0 && a.cut < 1.0, "cfl_cut", "a cut-back factor 0 < f < 1");
  a.max = t.number_or("cfl_max", std::max(a.max, c.cfl));
  t.expect(a.max >= c.cfl, "cfl_max", "a ceiling at or above the starting cfl");
  a.min = t.number_or("cfl_min", std::min(a.min, c.cfl));
  t.expect(a.min > 0.0 && a.min <= c.cfl, "cfl_min", "a floor 0 < cfl_min <= cfl");
  if (!steady) {
    c.dt = units.time(t, "dt");
    t.expect(c.dt > 0.0, "dt",
             units.scales.dimensional ? "a positive time step" : "a positive non-dimensional time step");
  }
  c.newton = int(t.integer_in_or("newton_iterations", 1, 100, 1, "1 to 100 Newton sub-iterations"));
  c.inner = int(t.integer_in_or("inner_iterations", 1, 1000, 4, "1 to 1000 Gauss-Seidel sweeps"));
  c.inner_tolerance = t.number_or("inner_tolerance", 0.0);
  t.expect(c.inner_tolerance >= 0.0 && c.inner_tolerance < 1.0, "inner_tolerance", "a fraction 0 <= tol < 1");
  // Dual time stepping's pseudo-time CFL (flow/time_stepper.hpp StepControls::pseudo_cfl): unsteady runs.
  c.pseudo_cfl = t.number_or("pseudo_cfl", 0.0);
  t.expect(c.pseudo_cfl >= 0.0 && std::isfinite(c.pseudo_cfl), "pseudo_cfl",
           "a pseudo-time CFL number > 0, or 0 (no pseudo-time term)");
  if (steady && t.has("pseudo_cfl"))
    t.fail("pseudo_cfl", "no pseudo_cfl in a steady run: its local time steps are set by cfl already");
  cfg.time.residual_orders = t.number_or("residual_orders", 0.0);
  t.expect(cfg.time.residual_orders >= 0.0 && cfg.time.residual_orders < 17.0, "residual_orders",
           "0 (never stop early) or the orders of magnitude of residual drop to stop at");
  long prev = 0;
  for (const Table& s : t.tables("schedule")) {
    flow::ScheduleEntry e;
    e.at_step = s.integer("at_step");
    s.expect(e.at_step >= 1 && e.at_step <= max_steps && e.at_step > prev, "at_step",
             "a step number above the previous entry's");
    prev = e.at_step;
    if (s.has("dt")) {
      e.dt = units.time(s, "dt");
      s.expect(*e.dt > 0, "dt", "a positive time step");
    }
    if (s.has("cfl")) {
      e.cfl = s.number("cfl");
      s.expect(*e.cfl > 0, "cfl", "a positive CFL number");
    }
    if (s.has("newton_iterations")) {
      e.newton = int(s.integer_in("newton_iterations", 1, 100, "1 to 100 Newton sub-iterations"));
    }
    if (s.has("inner_iterations")) {
      e.inner = int(s.integer_in("inner_iterations", 1, 1000, "1 to 1000 Gauss-Seidel sweeps"));
    }
    if (s.has("inner_tolerance")) {
      e.inner_tolerance = s.number("inner_tolerance");
      s.expect(*e.inner_tolerance >= 0 && *e.inner_tolerance < 1, "inner_tolerance",
               "a fraction 0 <= tol < 1");
    }
    if (s.has("pseudo_cfl")) {
      e.pseudo_cfl = s.number("pseudo_cfl");
      s.expect(*e.pseudo_cfl >= 0 && std::isfinite(*e.pseudo_cfl), "pseudo_cfl",
               "a pseudo-time CFL number > 0, or 0 (no pseudo-time term)");
    }
    if (s.has("update_limit")) {
      e.update_limit = s.number("update_limit");
      s.expect(*e.update_limit >= 0.0 && *e.update_limit < 1.0, "update_limit",
               "a fraction 0 <= f < 1 of a cell's density and pressure one update may take away (0: off)");
    }
    cfg.time.schedule.push_back(e);
  }

  // Bodies and frame C: after the blocks (their regions get body tags) and [time] (a steady run refuses
  // motion, a pose table must cover the run).
  std::vector<int> body_table;  // the [[body]] table of each body
  {
    std::vector<std::string> block_names;
    for (const BlockTables& bt : block_tables) block_names.push_back(bt.name);
    body_table = parse_frame_and_bodies(root, units, block_names, cfg, options.free_flight);
  }
  // A store's background is centred on its CG at its body's pose at t = 0.
  finish_store_backgrounds(store_tables, cfg, block_tables);
  // Overset settings: after the blocks (priorities, `overset` regions) and the bodies (their groups).
  parse_overset(root, block_tables, body_table, cfg);

  // Still air is a valid free stream only when some grid moves through it (the translating frame).
  const bool any_motion =
      bodies_move(cfg) ||
      std::any_of(cfg.blocks.begin(), cfg.blocks.end(), [](const coupling::FlowBlockConfig& b) {
        return norm(b.motion.velocity) > 0.0 || norm(b.motion.omega) > 0.0;
      });
  fs.expect(cfg.freestream.mach > 0.0 || any_motion, "mach",
            "a Mach number 0 < M < 50 (M = 0 only with a moving grid)");

  if (const auto o = root.optional_table("output")) {
    cfg.output.stem = o->file_name_part_or("stem", "flow");
    if (o->has("at_steps"))
      for (std::int64_t s : o->integer_list("at_steps")) {
        o->expect(s >= 1 && s <= max_steps, "at_steps", fmt::format("step numbers 1 to {}", max_steps));
        cfg.output.at_steps.push_back(long(s));
      }
    cfg.output.every = o->integer_in_or("every", 0, max_steps, 0, "0 (never) or a positive step interval");
    cfg.output.vtk = o->boolean_or("vtk", true);
    cfg.output.plot3d = o->boolean_or("plot3d", true);
    cfg.output.cgns = o->boolean_or("cgns", false);
    if (o->has("load_units")) {
      const std::string lu = o->string("load_units");
      if (lu != "si" && lu != "imperial")
        o->fail("load_units", fmt::format("found \"{}\", expected one of \"si\" (N, N m), \"imperial\" (lbf, "
                                          "ft lbf)",
                                          lu));
      if (!units.scales.dimensional)
        o->fail("load_units",
                fmt::format("found \"{}\", expected no load_units in a non-dimensional deck (its "
                            "loads are non-dimensional): give [freestream] altitude, or pressure "
                            "and temperature",
                            lu));
      cfg.load_units = lu == "imperial" ? coupling::LoadUnits::imperial : coupling::LoadUnits::si;
    }
    cfg.output.checkpoint_every =
        o->integer_in_or("checkpoint_every", 0, max_steps, 0, "0 (at the end only) or a positive interval");
    cfg.output.checkpoint_minutes = o->number_or("checkpoint_minutes", 10.0);
    o->expect(std::isfinite(cfg.output.checkpoint_minutes) && cfg.output.checkpoint_minutes >= 0.0,
              "checkpoint_minutes", "minutes of wall time >= 0 (0: by steps only)");
    int pn = 0;
    std::set<std::string> probe_names;
    for (const Table& p : o->tables("probe")) {
      coupling::ProbeConfig pc;
      pc.name = p.file_name_part_or("name", fmt::format("probe{}", ++pn));
      p.expect(probe_names.insert(pc.name).second, "name", "a name no other probe has (it names its files)");
      // <name>_<step>.csv must not be the wall table's file (coupling/flow_output.hpp).
      p.expect(pc.name != "wall_surface", "name", "a name other than wall_surface (the wall table's files)");
      pc.start = units.point(p, "start");
      pc.end = units.point(p, "end");
      pc.count = int(p.integer_in_or("count", 1, 1000000, 101, "1 to 1000000 sample points"));
      cfg.output.probes.push_back(pc);
    }
  }

  cfg.quality = parse_quality_limits(root);
  if (options.read_rest) options.read_rest(cfg, units);
  // Unknown keys first (a misspelt key may be why a face has no condition), then the grid checks.
  root.deck().finish();
  check_flow_blocks(cfg, block_tables, interface_tables);
  return cfg;
}

}  // namespace freeflight::deck
