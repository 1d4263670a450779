#include "case/flow_block_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "case/body_deck.hpp"
#include "case/boundary_coverage.hpp"
#include "case/memory_estimate.hpp"
#include "coupling/flow_connectivity.hpp"
#include "coupling/flow_grids.hpp"
#include "coupling/frame_motion.hpp"
#include "grid/generators.hpp"
#include "grid/grid_quality.hpp"
#include "grid/metrics.hpp"

namespace freeflight::deck {

namespace {

using coupling::BlockSource;
using coupling::FlowBlockConfig;

std::string label(std::size_t b, const BlockTables& t) { return fmt::format("block {} '{}'", b + 1, t.name); }

std::string_view cells_key(const FlowBlockConfig& bc) {
  return bc.source == BlockSource::plot3d ? "file" : "cells";
}

void check_memory(const coupling::FlowConfig& cfg, const std::vector<BlockTables>& tables,
                  const std::vector<std::array<int, 3>>& cells) {
  double bytes = 0.0, total_cells = 0.0;
  std::size_t largest = 0;
  // A block that turns keeps its reference geometry too: a body's (it may turn at any time), or one whose
  // [block.motion] rotates.
  std::vector<bool> turns(cells.size(), false);
  for (const coupling::FlowBodyConfig& body : cfg.bodies)
    for (const int b : body.blocks)
      if (b >= 0 && std::size_t(b) < turns.size()) turns[std::size_t(b)] = true;
  for (std::size_t b = 0; b < cells.size() && b < cfg.blocks.size(); ++b)
    if (cfg.blocks[b].motion.rotates()) turns[b] = true;
  for (std::size_t b = 0; b < cells.size(); ++b) {
    bytes += flow_block_bytes(cells[b], turns[b]);
    const double n = double(cells[b][0]) * double(cells[b][1]) * double(cells[b][2]);
    if (n > double(cells[largest][0]) * double(cells[largest][1]) * double(cells[largest][2])) largest = b;
    total_cells += n;
  }
  const std::optional<double> memory = physical_memory_bytes();
  if (!memory || bytes <= *memory) return;
  tables[largest].block.fail(
      cells_key(cfg.blocks[largest]),
      fmt::format("the grid of {:.4g} cells needs about {} for the flow arrays ({:.0f} bytes per cell), "
                  "more than this machine's {} of memory",
                  total_cells, human_bytes(bytes), bytes / total_cells, human_bytes(*memory)));
}

// The grid of a generator block, its generator's complaints located at the deck; nothing where this
// build cannot make it yet.
std::optional<grid::StructuredBlock> generate(const FlowBlockConfig& bc, const BlockTables& t) {
  try {
    switch (bc.source) {
      case BlockSource::box:
        return grid::make_box(bc.box);
      case BlockSource::ramp:
        return grid::make_ramp(bc.ramp);
      case BlockSource::wavy_box:
        return grid::make_wavy_box(bc.wavy);
      case BlockSource::plot3d:
      case BlockSource::cgns:
      case BlockSource::store:  // generated with the deck's [[store]] when it was read
        return t.grid;
      case BlockSource::cylinder_ogrid:
        return grid::make_cylinder_block(bc.cylinder);
      case BlockSource::sphere:
        return grid::make_sphere(bc.sphere);
    }
  } catch (const InputError& e) {
    t.block.fail("generator", e.what());
  }
  return std::nullopt;
}

// The block's tangent_wall regions, where the quality measures take the first wall spacing.
std::vector<grid::WallPatch> wall_patches(const FlowBlockConfig& bc) {
  std::vector<grid::WallPatch> walls;
  for (const flow::BoundaryRegion& r : bc.boundaries)
    if (r.kind == flow::BcKind::tangent_wall) walls.push_back({r.side, r.cells});
  return walls;
}

// The cells' quality against the deck's [grid_quality] limits (grid/grid_quality.hpp), after the geometry
// is valid (the measures assume right-handed cells); located at the block's grid key.
void check_block_quality(const coupling::FlowConfig& cfg, const FlowBlockConfig& bc, const BlockTables& t,
                         const grid::StructuredBlock& g) {
  const bool read = bc.source == BlockSource::plot3d || bc.source == BlockSource::cgns;
  const std::string_view key = read ? "file" : "generator";
  try {
    const grid::BlockMetrics m = grid::checked_metrics(g);
    const std::vector<grid::WallPatch> walls = wall_patches(bc);
    grid::check_quality(g, grid::block_quality(g, m, walls), cfg.quality);
  } catch (const InputError& e) {
    t.block.fail(key, e.what());
  }
}

// The interface patches each block receives on, with the [[interface]] each came from (npos: not from
// the deck, e.g. automatic).
struct Receivers {
  std::vector<grid::BlockInterface> entries;
  std::vector<std::size_t> deck_index;
  void add(grid::BlockInterface f, std::size_t deck) {
    entries.push_back(std::move(f));
    deck_index.push_back(deck);
  }
};

// Both receiving sides of each deck interface. The offset of the transform is not known without the
// grids (nor needed to count coverage).
std::vector<Receivers> deck_receivers(const coupling::FlowConfig& cfg) {
  std::vector<Receivers> r(cfg.blocks.size());
  for (std::size_t i = 0; i < cfg.connectivity.interfaces.size(); ++i) {
    const coupling::InterfaceConfig& c = cfg.connectivity.interfaces[i];
    grid::BlockInterface a;
    a.block = c.block_a;
    a.side = c.side_a;
    a.cells = c.cells_a;
    a.donor = c.block_b;
    a.origin = c.origin;
    if (c.transform)
      for (int d = 0; d < 3; ++d) {
        a.to_donor.axis[d] = std::abs((*c.transform)[d]) - 1;
        a.to_donor.sign[d] = (*c.transform)[d] < 0 ? -1 : 1;
      }
    grid::BlockInterface b = a;
    b.block = c.block_b;
    b.side = c.side_b;
    b.cells = c.cells_b;
    b.donor = c.block_a;
    b.to_donor = a.to_donor.inverse();
    r[std::size_t(a.block)].add(a, i);
    r[std::size_t(b.block)].add(b, i);
  }
  return r;
}

// What an uncovered face cell means: an error (no automatic connection, or it found nothing there), or
// not known yet (some grid cannot be made by this build, so automatic connection cannot be tried).
enum class Uncovered { error_not_automatic, automatic_found_none, not_yet_known };

// The key a coverage error about an item is located at: the region's range or face, the interface's.
[[noreturn]] void fail_at(const Table& t, std::string_view message, std::string_view range_key,
                          std::string_view face_key) {
  t.fail(t.has(range_key) ? range_key : face_key, message);
}

void check_coverage(std::size_t b, const FlowBlockConfig& bc, const BlockTables& t, const Receivers& r,
                    const std::vector<Table>& interface_tables, Uncovered uncovered) {
  const std::optional<CoverageProblem> p = uncovered == Uncovered::not_yet_known
                                               ? find_covered_twice(t.cells, bc.boundaries, r.entries)
                                               : find_coverage_problem(t.cells, bc.boundaries, r.entries);
  if (!p) return;
  std::vector<std::string> where;
  for (const Table& region : t.boundaries) where.push_back(file_line(region));
  std::string message = fmt::format("{} {}", label(b, t), describe(*p, t.cells, where, r.entries));
  if (p->kind == CoverageProblem::Kind::uncovered) {
    message += uncovered == Uncovered::automatic_found_none
                   ? ", and no other block face coincides with them for automatic connection"
                   : " ([connectivity] automatic = false)";
    t.block.fail("boundary", message);
  }
  if (p->second.source == CoverItem::Source::region)
    fail_at(t.boundaries[p->second.index], message, "range", "face");
  const std::size_t deck = r.deck_index[p->second.index];
  if (deck < interface_tables.size()) fail_at(interface_tables[deck], message, "ranges", "faces");
  t.block.fail("boundary", message);
}

// The four corners of the face on `side` of interior cell c, in cyclic order.
std::array<Vec3, 4> face_vertices(const grid::StructuredBlock& g, flow::Side side, std::array<int, 3> c) {
  const int d = flow::side_dir(side);
  const int t1 = d == 0 ? 1 : 0, t2 = d == 2 ? 1 : 2;
  if (flow::side_is_high(side)) c[std::size_t(d)] += 1;  // the vertex plane on the high side
  std::array<int, 3> c1 = c, c2 = c, c3 = c;
  c1[std::size_t(t1)] += 1;
  c2[std::size_t(t1)] += 1;
  c2[std::size_t(t2)] += 1;
  c3[std::size_t(t2)] += 1;
  return {g.vertex(c[0], c[1], c[2]), g.vertex(c1[0], c1[1], c1[2]), g.vertex(c2[0], c2[1], c2[2]),
          g.vertex(c3[0], c3[1], c3[2])};
}

// The face of cell (a, b) of a region's side: centre and unit normal, from its four vertices.
struct FacePoint {
  Vec3 centre, normal;
};
FacePoint face_point(const grid::StructuredBlock& g, flow::Side side, std::array<int, 3> c) {
  const std::array<Vec3, 4> v = face_vertices(g, side, c);
  const Vec3 n = cross(v[2] - v[0], v[3] - v[1]);
  return {(v[0] + v[1] + v[2] + v[3]) * 0.25, n / norm(n)};
}

// The interfaces the run will have besides the deck's own: the grid files' (CGNS Zone1to1) and the
// automatic ones, from the same functions the run calls (coupling/flow_connectivity.hpp), which also check
// the vertices of every [[interface]] and periodic pair.
void add_run_interfaces(const std::vector<grid::StructuredBlock>& grids, const coupling::FlowConfig& cfg,
                        std::vector<Receivers>& receivers) {
  const std::vector<grid::BlockInterface> files = coupling::file_interfaces(cfg);
  for (const grid::BlockInterface& f : files) receivers[std::size_t(f.block)].add(f, std::size_t(-1));
  for (grid::BlockInterface& f : coupling::connect_blocks(cfg, grids, files))
    if (f.origin == "automatic") receivers[std::size_t(f.block)].add(std::move(f), std::size_t(-1));
}

std::string cells_text(const flow::BoundaryRegion& r) {
  const int d = flow::side_dir(r.side);
  const int a = d == 0 ? 1 : 0, b = d == 2 ? 1 : 2;
  return fmt::format("{} {}..{}, {} {}..{}", "ijk"[a], r.cells.lo[a] + 1, r.cells.hi[a], "ijk"[b],
                     r.cells.lo[b] + 1, r.cells.hi[b]);
}

// A periodic region becomes an interface of the block with itself: it needs a partner over the same cells
// on the opposite face (imin with imax, ...), paired in deck order as the run pairs them
// (coupling::pair_periodic_regions).
void check_periodic_partners(std::size_t b, const FlowBlockConfig& bc, const BlockTables& t) {
  const std::size_t p = coupling::pair_periodic_regions(bc.boundaries).unpaired;
  if (p == coupling::PeriodicPairs::none) return;
  const flow::BoundaryRegion& r = bc.boundaries[p];
  auto size = [&](int e) {
    const int d = flow::side_dir(r.side);
    const int dir = e == 0 ? (d == 0 ? 1 : 0) : (d == 2 ? 1 : 2);
    return r.cells.hi[dir] - r.cells.lo[dir];
  };
  const auto opposite = static_cast<flow::Side>(int(r.side) ^ 1);
  t.boundaries[p].fail(
      "kind", fmt::format("{}: periodic region {} (face {}, cells {}) has no partner: expected a "
                          "periodic region of {} x {} cells on face {} of the same block",
                          label(b, t), p + 1, flow::to_string(r.side), cells_text(r), size(0), size(1),
                          flow::to_string(opposite)));
}

// A polar axis is a face collapsed to a line: every face cell of the region has (next to) no area.
void check_polar_axes(std::size_t b, const FlowBlockConfig& bc, const BlockTables& t,
                      const grid::StructuredBlock& g) {
  for (std::size_t r = 0; r < bc.boundaries.size(); ++r) {
    const flow::BoundaryRegion& reg = bc.boundaries[r];
    if (reg.kind != flow::BcKind::polar_axis) continue;
    const int d = flow::side_dir(reg.side);
    IndexBox box = reg.cells;
    box.lo[d] = flow::side_is_high(reg.side) ? t.cells[std::size_t(d)] - 1 : 0;
    box.hi[d] = box.lo[d] + 1;
    for_each_index(box, [&](int i, int j, int k) {
      const std::array<Vec3, 4> v = face_vertices(g, reg.side, {i, j, k});
      double longest = 0.0;
      for (int e = 0; e < 4; ++e)
        longest = std::max(longest, norm(v[std::size_t((e + 1) % 4)] - v[std::size_t(e)]));
      const double area = 0.5 * norm(cross(v[2] - v[0], v[3] - v[1]));
      // Round-off of a generated axis is ~1e-16 of the edge squared.
      if (area <= 1e-10 * longest * longest) return;
      t.boundaries[r].fail(
          "kind",
          fmt::format("{}: boundary region {} (face {}) is a polar axis, but its face at cell ({}, "
                      "{}, {}) has area {:.4g} (edges up to {:.4g}): a polar axis must be a face "
                      "collapsed to a line",
                      label(b, t), r + 1, flow::to_string(reg.side), i + 1, j + 1, k + 1, area, longest));
    });
  }
}

// A symmetry plane stands for the mirror half of the flow: it may slide and turn within itself, but a
// grid speed through it has no mirror image (the run was silently wrong).
void check_symmetry_motion(std::size_t b, const FlowBlockConfig& bc, const BlockTables& t,
                           const grid::StructuredBlock& g) {
  const flow::GridMotion& m = bc.motion;
  if (!t.motion || (norm(m.velocity) == 0.0 && !m.rotates())) return;
  // Round-off of the face normals of a plane (the generators and any planar Plot3D face): far below this.
  double extent = 0.0;
  for_each_index(g.vertex_box(),
                 [&](int i, int j, int k) { extent = std::max(extent, norm(g.vertex(i, j, k) - m.point)); });
  const double tolerance = 1e-9 * (norm(m.velocity) + norm(m.omega) * extent);
  for (std::size_t r = 0; r < bc.boundaries.size(); ++r) {
    const flow::BoundaryRegion& reg = bc.boundaries[r];
    if (reg.kind != flow::BcKind::symmetry) continue;
    const int d = flow::side_dir(reg.side);
    IndexBox box = reg.cells;
    box.lo[d] = flow::side_is_high(reg.side) ? g.cells()[std::size_t(d)] - 1 : 0;
    box.hi[d] = box.lo[d] + 1;
    for_each_index(box, [&](int i, int j, int k) {
      const FacePoint f = face_point(g, reg.side, {i, j, k});
      const double through_translation = dot(m.velocity, f.normal);
      const double through = through_translation + dot(cross(m.omega, f.centre - m.point), f.normal);
      if (std::abs(through) <= tolerance) return;
      const bool by_translation = std::abs(through_translation) > tolerance;
      t.motion->fail(
          by_translation ? "velocity" : "rate",
          fmt::format(
              "{}: the grid moves through its symmetry plane (boundary region {}, face {}, normal "
              "({:.4g}, {:.4g}, {:.4g})) at speed {:.4g} at cell ({}, {}, {}), but a symmetry plane may "
              "only move within itself",
              label(b, t), r + 1, flow::to_string(reg.side), f.normal.x + 0.0, f.normal.y + 0.0,
              f.normal.z + 0.0, through, i + 1, j + 1, k + 1));
    });
  }
}

// The fastest vertex of a rotating block: a tip at Mach 50 or more is a unit slip (a rate in degrees, or
// a grid much larger than meant), as for the translation speed.
void check_rotation_speed(std::size_t b, const FlowBlockConfig& bc, const BlockTables& t,
                          const grid::StructuredBlock& g) {
  const flow::GridMotion& m = bc.motion;
  if (!m.rotates()) return;
  double fastest = 0.0;
  for_each_index(g.vertex_box(), [&](int i, int j, int k) {
    fastest = std::max(fastest, norm(m.velocity + cross(m.omega, g.vertex(i, j, k) - m.point)));
  });
  if (fastest >= 50.0)
    t.motion->fail("rate",
                   fmt::format("found {}, expected a rate that keeps the grid below Mach 50 ({} moves at "
                               "Mach {:.4g} at its farthest vertex: radians per unit time, not degrees?)",
                               t.motion->raw("rate"), label(b, t), fastest));
}

// The times at which the bodies' and the frame's motion is checked: the run's start and end, 64 instants
// between, and every row of a pose table in that span (a constant or oscillating motion is caught at any
// instant; a table between its rows follows a spline of its rows).
std::vector<double> motion_check_times(const coupling::FlowConfig& cfg) {
  const double end = run_end_time(cfg.time);
  std::vector<double> times = {0.0};
  for (int n = 1; n <= 64 && end > 0.0; ++n) times.push_back(end * n / 64.0);
  for (const coupling::FlowBodyConfig& b : cfg.bodies)
    if (const auto* table = std::get_if<motion::PoseTable>(&b.motion))
      for (const double t : table->time)
        if (t > 0.0 && t < end) times.push_back(t);
  return times;
}

// With bodies or a frame (coupling/frame_motion.hpp), each block's motion is its body's pose history or
// V_C: the same two checks as for [block.motion], over the run's time. A symmetry plane may only slide
// and turn within itself; a grid point at Mach 50 or more is a unit slip.
void check_body_motion(const coupling::FlowConfig& cfg, const std::vector<grid::StructuredBlock>& grids) {
  if (cfg.bodies.empty() && cfg.frame.follow_body < 0 && norm(cfg.frame.velocity) == 0.0) return;
  const std::vector<int> body = coupling::body_of_blocks(cfg.bodies, cfg.blocks.size());
  auto where = [&](int b) {
    return b >= 0 ? fmt::format("body '{}' ({})", cfg.bodies[std::size_t(b)].name,
                                cfg.bodies[std::size_t(b)].origin)
                  : std::string("[frame] velocity");
  };
  for (const double t : motion_check_times(cfg)) {
    const coupling::FrameState fs = coupling::frame_state(cfg.frame, cfg.bodies, t);
    for (std::size_t k = 0; k < grids.size(); ++k) {
      const int b = body[k];
      flow::GridPose p;
      p.velocity = fs.velocity;
      if (b >= 0) {
        p.pose = fs.in_c[std::size_t(b)].pose;
        p.velocity = fs.in_c[std::size_t(b)].velocity + fs.velocity;
        p.omega = fs.in_c[std::size_t(b)].omega;
      }
      const grid::StructuredBlock& g = grids[k];
      double fastest = 0.0, extent = 0.0;
      for_each_index(g.vertex_box(), [&](int i, int j, int kk) {
        const Vec3 x = p.pose.apply(g.vertex(i, j, kk));
        fastest = std::max(fastest, norm(p.velocity_at(x)));
        extent = std::max(extent, norm(x - p.pose.t));
      });
      if (fastest >= 50.0)
        throw InputError(fmt::format(
            "{}: block {} '{}' moves at Mach {:.4g} at its farthest vertex at t = {:.6g}, expected below "
            "Mach "
            "50 (speeds in free-stream speeds of sound and rates in radians per unit time, or with units?)",
            where(b), k + 1, g.name(), fastest, t));
      const double tolerance = 1e-9 * (norm(p.velocity) + norm(p.omega) * extent);
      const std::vector<flow::BoundaryRegion>& regions = cfg.blocks[k].boundaries;
      for (std::size_t r = 0; r < regions.size(); ++r) {
        const flow::BoundaryRegion& reg = regions[r];
        if (reg.kind != flow::BcKind::symmetry) continue;
        const int d = flow::side_dir(reg.side);
        IndexBox box = reg.cells;
        box.lo[d] = flow::side_is_high(reg.side) ? g.cells()[std::size_t(d)] - 1 : 0;
        box.hi[d] = box.lo[d] + 1;
        for_each_index(box, [&](int i, int j, int kk) {
          const FacePoint f = face_point(g, reg.side, {i, j, kk});
          const Vec3 n = p.pose.apply_vector(f.normal);
          const double through = dot(p.velocity_at(p.pose.apply(f.centre)), n);
          if (std::abs(through) <= tolerance) return;
          throw InputError(fmt::format(
              "{}: block {} '{}' moves through its symmetry plane (boundary region {}, face {}, normal "
              "({:.4g}, {:.4g}, {:.4g}) at its reference pose) at speed {:.4g} at cell ({}, {}, {}) at t = "
              "{:.6g}, but a symmetry plane may only move within itself",
              where(b), k + 1, g.name(), r + 1, flow::to_string(reg.side), f.normal.x + 0.0, f.normal.y + 0.0,
              f.normal.z + 0.0, through, i + 1, j + 1, kk + 1, t));
        });
      }
    }
  }
}

}  // namespace

void check_flow_blocks(const coupling::FlowConfig& cfg, std::vector<BlockTables>& tables,
                       const std::vector<Table>& interfaces) {
  std::vector<std::array<int, 3>> cells;
  for (const BlockTables& t : tables) cells.push_back(t.cells);
  check_memory(cfg, tables, cells);
  // Automatic connection needs every grid at once; without it one block's grid at a time is held.
  std::vector<grid::StructuredBlock> grids;
  std::size_t made = 0;
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const FlowBlockConfig& bc = cfg.blocks[b];
    const BlockTables& t = tables[b];
    std::optional<grid::StructuredBlock> g = generate(bc, t);
    if (g) coupling::scale_grid(*g, cfg.grid_scale);  // in flow units, as the motion's point and speeds
    if (bc.motion.rotates() && cfg.time.integrator == flow::Integrator::steady)
      t.motion->fail("rate",
                     fmt::format("found {}, expected no rotation in a steady run (integrator = \"steady\" "
                                 "would freeze the grid): rotate with integrator = \"bdf2\" or "
                                 "\"backward_euler\"",
                                 t.motion->raw("rate")));
    check_periodic_partners(b, bc, t);
    if (g) {
      check_block_quality(cfg, bc, t, *g);
      check_polar_axes(b, bc, t, *g);
      check_rotation_speed(b, bc, t, *g);
      check_symmetry_motion(b, bc, t, *g);
      ++made;
      grids.push_back(std::move(*g));
    }
  }

  if (made == cfg.blocks.size()) check_body_motion(cfg, grids);

  std::vector<Receivers> receivers = deck_receivers(cfg);
  Uncovered uncovered = Uncovered::error_not_automatic;
  // Twice-covered faces first: they need no grid.
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b)
    check_coverage(b, cfg.blocks[b], tables[b], receivers[b], interfaces, Uncovered::not_yet_known);
  if (made < cfg.blocks.size()) return;  // some grid cannot be made here: the run checks the rest
  add_run_interfaces(grids, cfg, receivers);
  if (cfg.connectivity.automatic) uncovered = Uncovered::automatic_found_none;
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b)
    check_coverage(b, cfg.blocks[b], tables[b], receivers[b], interfaces, uncovered);
}

std::string file_line(const Table& t) {
  std::string w = t.where();
  const std::size_t colon = w.rfind(':');
  return colon == std::string::npos ? w : w.substr(0, colon);
}

}  // namespace freeflight::deck
