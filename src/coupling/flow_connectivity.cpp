#include "coupling/flow_connectivity.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>

#include "core/error.hpp"
#include "grid/interface_detection.hpp"
#include "grid/patch_match.hpp"
#include "grid/structured_block.hpp"

namespace freeflight::coupling {

namespace {

using grid::BlockInterface;
// A face patch as the deck names it: a side and the cells next to it (flow::BoundaryRegion convention).
struct FacePatch {
  grid::Side side = grid::Side::imin;
  IndexBox cells;
};

std::string patch_text(const grid::StructuredBlock& g, const FacePatch& p) {
  return fmt::format("{} face {} cells ({},{},{})..({},{},{})", grid::describe(g), name_of(p.side),
                     p.cells.lo[0] + 1, p.cells.lo[1] + 1, p.cells.lo[2] + 1, p.cells.hi[0], p.cells.hi[1],
                     p.cells.hi[2]);
}

void add_pair(std::vector<BlockInterface>& out, const BlockInterface& f) {
  out.push_back(f);
  out.push_back(grid::reversed(f));
}

// A deck [[interface]]: its orientation checked, or found, from the vertices.
BlockInterface explicit_interface(const InterfaceConfig& ic, std::span<const grid::StructuredBlock> grids,
                                  double tolerance) {
  const grid::StructuredBlock& a = grids[std::size_t(ic.block_a)];
  const grid::StructuredBlock& b = grids[std::size_t(ic.block_b)];
  const FacePatch pa{ic.side_a, ic.cells_a}, pb{ic.side_b, ic.cells_b};
  if (ic.transform) {
    const std::array<int, 3>& code = *ic.transform;
    grid::IndexTransform orientation;
    for (int d = 0; d < 3; ++d) {
      orientation.axis[d] = std::abs(code[d]) - 1;
      orientation.sign[d] = code[d] < 0 ? -1 : 1;
    }
    const std::optional<BlockInterface> oriented =
        grid::oriented_patch(a.cells(), ic.side_a, ic.cells_a, ic.block_a, b.cells(), ic.side_b, ic.cells_b,
                             ic.block_b, orientation);
    if (!oriented)
      throw InputError(fmt::format(
          "{}: interface: transform [{}, {}, {}] does not take {} onto {} (the face directions, their senses "
          "or the patch sizes do not fit)",
          ic.origin, code[0], code[1], code[2], patch_text(a, pa), patch_text(b, pb)));
    BlockInterface f = *oriented;
    f.origin = ic.origin;
    if (!grid::patch_vertices_match(grids, f, tolerance))
      throw InputError(fmt::format(
          "{}: interface: under transform [{}, {}, {}] the vertices of {} do not coincide with those of {} "
          "(tolerance {:.3g} of the local cell edge): the faces are not point-matched",
          ic.origin, code[0], code[1], code[2], patch_text(a, pa), patch_text(b, pb), tolerance));
    return f;
  }
  std::optional<BlockInterface> f = grid::match_patches(grids, ic.block_a, ic.side_a, ic.cells_a, ic.block_b,
                                                        ic.side_b, ic.cells_b, {}, tolerance);
  if (!f)
    throw InputError(fmt::format(
        "{}: interface: the vertices of {} do not coincide with those of {} in any of the 24 index "
        "orientations (tolerance {:.3g} of the local cell edge); check the blocks, faces and ranges",
        ic.origin, patch_text(a, pa), patch_text(b, pb), tolerance));
  f->origin = ic.origin;
  return *f;
}

// Periodic pairs of one block: each low-side region with the region of the same cells on the opposite
// side, joined with the period as translation (paired in deck order, as the deck's check pairs them).
void periodic_interfaces(const FlowBlockConfig& bc, std::span<const grid::StructuredBlock> grids, int block,
                         double tolerance, std::vector<BlockInterface>& out) {
  const grid::StructuredBlock& g = grids[std::size_t(block)];
  const PeriodicPairs pp = pair_periodic_regions(bc.boundaries);
  if (pp.unpaired != PeriodicPairs::none) {
    const flow::BoundaryRegion& r = bc.boundaries[pp.unpaired];
    throw InputError(
        fmt::format("{}: the periodic region on {} has no periodic partner of the same cells on "
                    "the opposite face",
                    grid::describe(g), patch_text(g, FacePatch{r.side, r.cells})));
  }
  for (const auto& [p, q] : pp.pairs) {
    const flow::BoundaryRegion& lo = bc.boundaries[p];
    const int d = flow::side_dir(lo.side);
    const flow::BoundaryRegion& hi = bc.boundaries[q];
    // The period: a corner of the patch on its face minus the same corner on the opposite face.
    std::array<int, 3> va = lo.cells.lo, vb = lo.cells.lo;
    va[d] = flow::side_is_high(lo.side) ? g.cells()[std::size_t(d)] : 0;
    vb[d] = flow::side_is_high(hi.side) ? g.cells()[std::size_t(d)] : 0;
    const Vec3 shift = g.vertex(va[0], va[1], va[2]) - g.vertex(vb[0], vb[1], vb[2]);
    std::optional<BlockInterface> f =
        grid::match_patches(grids, block, lo.side, lo.cells, block, hi.side, hi.cells, shift, tolerance);
    if (!f)
      throw InputError(fmt::format(
          "{}: the periodic faces {} and {} are not a translation of each other (freeflight's periodic "
          "condition is translational; tolerance {:.3g} of the local cell edge)",
          grid::describe(g), name_of(lo.side), name_of(hi.side), tolerance));
    f->origin = fmt::format("periodic {}/{}", name_of(lo.side), name_of(hi.side));
    add_pair(out, *f);
  }
}

bool same_motion(const flow::GridMotion& a, const flow::GridMotion& b) {
  auto eq = [](const Vec3& x, const Vec3& y) { return x.x == y.x && x.y == y.y && x.z == y.z; };
  return eq(a.velocity, b.velocity) && eq(a.omega, b.omega) && (!a.rotates() || eq(a.point, b.point));
}

// Marks the face cells of `patch` as taken (no automatic interface there).
void mask_patch(grid::FaceMasks& masks, int block, grid::Side side, const IndexBox& cells) {
  masks.exclude(block, side, cells);
}

}  // namespace

PeriodicPairs pair_periodic_regions(const std::vector<flow::BoundaryRegion>& regions) {
  PeriodicPairs out;
  std::vector<char> paired(regions.size(), 0);
  for (std::size_t p = 0; p < regions.size(); ++p) {
    const flow::BoundaryRegion& a = regions[p];
    if (a.kind != flow::BcKind::periodic || paired[p]) continue;
    const int d = flow::side_dir(a.side);
    const auto opposite = static_cast<grid::Side>(int(a.side) ^ 1);
    for (std::size_t q = p + 1; q < regions.size() && !paired[p]; ++q) {
      const flow::BoundaryRegion& b = regions[q];
      if (b.kind != flow::BcKind::periodic || paired[q] || b.side != opposite) continue;
      bool same = true;
      for (int e = 0; e < 3; ++e)
        if (e != d && (b.cells.lo[e] != a.cells.lo[e] || b.cells.hi[e] != a.cells.hi[e])) same = false;
      if (!same) continue;
      paired[p] = paired[q] = 1;
      out.pairs.emplace_back(p, q);
    }
    if (!paired[p]) {
      out.unpaired = p;
      return out;
    }
  }
  return out;
}

std::vector<BlockInterface> connect_blocks(const FlowConfig& cfg,
                                           std::span<const grid::StructuredBlock> grids,
                                           std::span<const BlockInterface> from_files) {
  const double tol = cfg.connectivity.tolerance;
  std::vector<BlockInterface> out;
  for (const InterfaceConfig& ic : cfg.connectivity.interfaces)
    add_pair(out, explicit_interface(ic, grids, tol));
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b)
    periodic_interfaces(cfg.blocks[b], grids, int(b), tol, out);
  for (const BlockInterface& f : from_files) out.push_back(f);
  if (cfg.connectivity.automatic) {
    std::vector<std::array<int, 3>> cells;
    for (const grid::StructuredBlock& g : grids) cells.push_back(g.cells());
    grid::FaceMasks masks(cells);
    for (std::size_t b = 0; b < cfg.blocks.size(); ++b)
      for (const flow::BoundaryRegion& r : cfg.blocks[b].boundaries)
        mask_patch(masks, int(b), r.side, r.cells);
    for (const BlockInterface& f : out) mask_patch(masks, f.block, f.side, f.cells);
    for (BlockInterface& f : grid::find_interfaces(grids, &masks, tol)) {
      f.origin = "automatic";
      out.push_back(std::move(f));
    }
  }
  // Blocks move with their body (coupling/flow_bodies.hpp) or by their own [block.motion], never both.
  std::vector<int> body(cfg.blocks.size(), -1);
  for (std::size_t b = 0; b < cfg.bodies.size(); ++b)
    for (const int k : cfg.bodies[b].blocks) body[std::size_t(k)] = int(b);
  for (const BlockInterface& f : out)
    if (body[std::size_t(f.block)] != body[std::size_t(f.donor)] ||
        !same_motion(cfg.blocks[std::size_t(f.block)].motion, cfg.blocks[std::size_t(f.donor)].motion))
      throw InputError(
          fmt::format("{}: an interface ({}) joins {} to {}, which move differently; point-matched blocks "
                      "must move as one",
                      f.origin, name_of(f.side), grid::describe(grids[std::size_t(f.block)]),
                      grid::describe(grids[std::size_t(f.donor)])));
  return out;
}

}  // namespace freeflight::coupling
