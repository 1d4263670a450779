#include "coupling/flow_connectivity.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>

#include "core/error.hpp"
#include "grid/interface_detection.hpp"
#include "grid/patch_match.hpp"

namespace freeflight::coupling {

namespace {

using grid::BlockInterface;
using grid::FacePatch;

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
  BlockInterface f;
  f.block = ic.block_a;
  f.side = ic.side_a;
  f.cells = ic.cells_a;
  f.donor = ic.block_b;
  f.origin = ic.origin;
  if (ic.transform) {
    std::array<int, 3> axis{}, sign{};
    for (int d = 0; d < 3; ++d) {
      axis[d] = std::abs((*ic.transform)[d]) - 1;
      sign[d] = (*ic.transform)[d] < 0 ? -1 : 1;
    }
    const std::optional<grid::IndexTransform> t =
        grid::patch_transform(pa, a.cells(), pb, b.cells(), axis, sign);
    if (!t)
      throw InputError(fmt::format(
          "{}: interface: transform [{}, {}, {}] does not take {} onto {} (the face directions, their senses "
          "or the patch sizes do not fit)",
          ic.origin, (*ic.transform)[0], (*ic.transform)[1], (*ic.transform)[2], patch_text(a, pa),
          patch_text(b, pb)));
    const double m = grid::patch_mismatch(a, pa, b, *t, {});
    if (!(m <= tolerance))
      throw InputError(fmt::format(
          "{}: interface: under transform [{}, {}, {}] the vertices of {} are up to {:.3g} cell edges from "
          "those of {} (tolerance {:.3g}): the faces are not point-matched",
          ic.origin, (*ic.transform)[0], (*ic.transform)[1], (*ic.transform)[2], patch_text(a, pa), m,
          patch_text(b, pb), tolerance));
    f.to_donor = *t;
    return f;
  }
  const std::vector<grid::IndexTransform> ts = grid::matching_transforms(a, pa, b, pb, {}, tolerance);
  if (ts.empty())
    throw InputError(fmt::format(
        "{}: interface: the vertices of {} do not coincide with those of {} in any of the 24 index "
        "orientations (tolerance {:.3g} of the local cell edge); check the blocks, faces and ranges",
        ic.origin, patch_text(a, pa), patch_text(b, pb), tolerance));
  if (ts.size() > 1)
    throw InputError(fmt::format(
        "{}: interface: the vertices of {} match those of {} in {} orientations (a degenerate face); give "
        "`transform`",
        ic.origin, patch_text(a, pa), patch_text(b, pb), ts.size()));
  f.to_donor = ts[0];
  return f;
}

// Periodic pairs of one block: each low-side region with the region of the same cells on the opposite
// side, joined with the period as translation.
void periodic_interfaces(const FlowBlockConfig& bc, const grid::StructuredBlock& g, int block,
                         double tolerance, std::vector<BlockInterface>& out) {
  for (const flow::BoundaryRegion& lo : bc.boundaries) {
    if (lo.kind != flow::BcKind::periodic || flow::side_is_high(lo.side)) continue;
    const int d = flow::side_dir(lo.side);
    const flow::BoundaryRegion* hi = nullptr;
    for (const flow::BoundaryRegion& r : bc.boundaries) {
      if (r.kind != flow::BcKind::periodic || r.side != grid::side_of(d, true)) continue;
      bool same = true;
      for (int e = 0; e < 3; ++e)
        if (e != d && (r.cells.lo[e] != lo.cells.lo[e] || r.cells.hi[e] != lo.cells.hi[e])) same = false;
      if (same) hi = &r;
    }
    const FacePatch pa{lo.side, lo.cells};
    if (hi == nullptr)
      throw InputError(
          fmt::format("{}: the periodic region on {} has no periodic partner of the same cells on "
                      "the opposite face",
                      grid::describe(g), patch_text(g, pa)));
    const FacePatch pb{hi->side, hi->cells};
    const std::optional<grid::IndexTransform> t =
        grid::patch_transform(pa, g.cells(), pb, g.cells(), {0, 1, 2}, {1, 1, 1});
    if (!t) throw InputError(fmt::format("{}: periodic regions of different sizes", grid::describe(g)));
    std::array<int, 3> va = lo.cells.lo;
    va[d] = 0;
    const std::array<int, 3> vb = t->vertex(va);
    const Vec3 shift = g.vertex(va[0], va[1], va[2]) - g.vertex(vb[0], vb[1], vb[2]);
    const double m = grid::patch_mismatch(g, pa, g, *t, shift);
    if (!(m <= tolerance))
      throw InputError(
          fmt::format("{}: the periodic faces {} and {} are not a translation of each other (up to {:.3g} "
                      "cell edges off; "
                      "freeflight's periodic condition is translational)",
                      grid::describe(g), name_of(lo.side), name_of(hi->side), m));
    BlockInterface f;
    f.block = f.donor = block;
    f.side = lo.side;
    f.cells = lo.cells;
    f.to_donor = *t;
    f.translation = shift;
    f.origin = fmt::format("periodic {}/{}", name_of(lo.side), name_of(hi->side));
    add_pair(out, f);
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

std::vector<BlockInterface> connect_blocks(const FlowConfig& cfg,
                                           std::span<const grid::StructuredBlock> grids,
                                           std::span<const BlockInterface> from_files) {
  const double tol = cfg.connectivity.tolerance;
  std::vector<BlockInterface> out;
  for (const InterfaceConfig& ic : cfg.connectivity.interfaces)
    add_pair(out, explicit_interface(ic, grids, tol));
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b)
    periodic_interfaces(cfg.blocks[b], grids[b], int(b), tol, out);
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
  for (const BlockInterface& f : out)
    if (!same_motion(cfg.blocks[std::size_t(f.block)].motion, cfg.blocks[std::size_t(f.donor)].motion))
      throw InputError(
          fmt::format("{}: an interface ({}) joins {} to {}, which move differently; point-matched blocks "
                      "must move as one",
                      f.origin, name_of(f.side), grid::describe(grids[std::size_t(f.block)]),
                      grid::describe(grids[std::size_t(f.donor)])));
  return out;
}

}  // namespace freeflight::coupling
