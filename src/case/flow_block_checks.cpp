#include "case/flow_block_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "case/boundary_coverage.hpp"
#include "case/memory_estimate.hpp"
#include "grid/generators.hpp"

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
  for (std::size_t b = 0; b < cells.size(); ++b) {
    bytes += flow_block_bytes(cells[b]);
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

// The grid of a generator block, its generator's complaints located at the deck.
grid::StructuredBlock generate(const FlowBlockConfig& bc, const BlockTables& t) {
  try {
    switch (bc.source) {
      case BlockSource::box:
        return grid::make_box(bc.box);
      case BlockSource::ramp:
        return grid::make_ramp(bc.ramp);
      case BlockSource::wavy_box:
        return grid::make_wavy_box(bc.wavy);
      case BlockSource::plot3d:
        break;
    }
  } catch (const InputError& e) {
    t.block.fail("generator", e.what());
  }
  return *t.grid;
}

// "file:line" of a table (the column adds nothing when pointing at a table header).
std::string file_line(const Table& t) {
  std::string w = t.where();
  const std::size_t colon = w.rfind(':');
  return colon == std::string::npos ? w : w.substr(0, colon);
}

void check_coverage(std::size_t b, const FlowBlockConfig& bc, const BlockTables& t,
                    const std::array<int, 3>& cells) {
  const std::optional<CoverageProblem> p = find_coverage_problem(cells, bc.boundaries);
  if (!p) return;
  std::vector<std::string> where;
  for (const Table& r : t.boundaries) where.push_back(file_line(r));
  const std::string message = fmt::format("{} {}", label(b, t), describe(*p, cells, where));
  if (p->kind == CoverageProblem::Kind::uncovered) t.block.fail("boundary", message);
  const Table& second = t.boundaries[p->second];
  second.fail(second.has("range") ? "range" : "face", message);
}

// The face of cell (a, b) of a region's side: centre and unit normal, from its four vertices.
struct FacePoint {
  Vec3 centre, normal;
};
FacePoint face_point(const grid::StructuredBlock& g, flow::Side side, std::array<int, 3> c) {
  const int d = flow::side_dir(side);
  const int t1 = d == 0 ? 1 : 0, t2 = d == 2 ? 1 : 2;
  if (flow::side_is_high(side)) c[std::size_t(d)] += 1;  // the vertex plane on the high side
  std::array<int, 3> c1 = c, c2 = c, c3 = c;
  c1[std::size_t(t1)] += 1;
  c2[std::size_t(t1)] += 1;
  c2[std::size_t(t2)] += 1;
  c3[std::size_t(t2)] += 1;
  const Vec3 v0 = g.vertex(c[0], c[1], c[2]), v1 = g.vertex(c1[0], c1[1], c1[2]),
             v2 = g.vertex(c2[0], c2[1], c2[2]), v3 = g.vertex(c3[0], c3[1], c3[2]);
  const Vec3 n = cross(v2 - v0, v3 - v1);
  return {(v0 + v1 + v2 + v3) * 0.25, n / norm(n)};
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

}  // namespace

void check_flow_blocks(const coupling::FlowConfig& cfg, std::vector<BlockTables>& tables) {
  std::vector<std::array<int, 3>> cells;
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const FlowBlockConfig& bc = cfg.blocks[b];
    switch (bc.source) {
      case BlockSource::box:
        cells.push_back(bc.box.cells);
        break;
      case BlockSource::ramp:
        cells.push_back(bc.ramp.cells);
        break;
      case BlockSource::wavy_box:
        cells.push_back(bc.wavy.cells);
        break;
      case BlockSource::plot3d:
        cells.push_back(tables[b].grid->cells());
        break;
    }
  }
  check_memory(cfg, tables, cells);
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const FlowBlockConfig& bc = cfg.blocks[b];
    const BlockTables& t = tables[b];
    const grid::StructuredBlock g = generate(bc, t);
    if (bc.motion.rotates() && cfg.time.integrator == flow::Integrator::steady)
      t.motion->fail("rate",
                     fmt::format("found {}, expected no rotation in a steady run (integrator = \"steady\" "
                                 "would freeze the grid): rotate with integrator = \"bdf2\" or "
                                 "\"backward_euler\"",
                                 t.motion->raw("rate")));
    check_coverage(b, bc, t, cells[b]);
    check_rotation_speed(b, bc, t, g);
    check_symmetry_motion(b, bc, t, g);
  }
}

}  // namespace freeflight::deck
