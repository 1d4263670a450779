#include "grid/patch_match.hpp"

#include <algorithm>
#include <cmath>

#include "grid/interface_detection.hpp"

namespace freeflight::grid {

namespace {

// The face vertices over a patch of cells on `side` of a block of n cells.
IndexBox face_vertices(const std::array<int, 3>& n, Side side, const IndexBox& cells) {
  const int d = side_dir(side);
  IndexBox v = cells;
  for (int e = 0; e < 3; ++e) v.hi[e] += 1;
  v.lo[d] = side_is_high(side) ? n[d] : 0;
  v.hi[d] = v.lo[d] + 1;
  return v;
}

}  // namespace

bool patch_vertices_match(std::span<const StructuredBlock> blocks, const BlockInterface& f,
                          double relative_tolerance) {
  const StructuredBlock& r = blocks[std::size_t(f.block)];
  const StructuredBlock& d = blocks[std::size_t(f.donor)];
  const Side ds = donor_side(f);
  const int dd = side_dir(ds);
  const int plane = side_is_high(ds) ? d.cells()[dd] : 0;
  const IndexBox v = face_vertices(r.cells(), f.side, f.cells);
  bool ok = v.count() > 0;
  for_each_index(v, [&](int i, int j, int k) {
    if (!ok) return;
    const auto g = f.to_donor.vertex({i, j, k});
    if (!d.vertex_box().contains(g[0], g[1], g[2]) || g[dd] != plane) {
      ok = false;
      return;
    }
    const double dist = norm(r.vertex(i, j, k) - (d.vertex(g[0], g[1], g[2]) + f.translation));
    ok = dist <= std::min(coincidence_tolerance(r, {i, j, k}, relative_tolerance),
                          coincidence_tolerance(d, g, relative_tolerance));
  });
  return ok;
}

std::optional<BlockInterface> oriented_patch(const std::array<int, 3>& na, Side side_a,
                                             const IndexBox& cells_a, int block_a,
                                             const std::array<int, 3>& nb, Side side_b,
                                             const IndexBox& cells_b, int block_b, IndexTransform t) {
  const int da = side_dir(side_a), db = side_dir(side_b);
  // Out of a is into b: +db from b's low side, -db from its high side.
  const int normal_sign = (side_is_high(side_a) ? 1 : -1) * (side_is_high(side_b) ? -1 : 1);
  if (!t.proper() || t.axis[da] != db || t.sign[da] != normal_sign) return std::nullopt;
  const IndexBox va = face_vertices(na, side_a, cells_a);
  const IndexBox vb = face_vertices(nb, side_b, cells_b);
  // The offset that puts the image of a's patch vertices on b's: their lowest corners meet.
  const auto p = t.vertex(va.lo);
  const auto q = t.vertex({va.hi[0] - 1, va.hi[1] - 1, va.hi[2] - 1});
  for (int e = 0; e < 3; ++e) {
    const int lo = std::min(p[e], q[e]), hi = std::max(p[e], q[e]) + 1;
    if (hi - lo != vb.size(e)) return std::nullopt;
    t.offset[e] = vb.lo[e] - lo;
  }
  BlockInterface f;
  f.block = block_a;
  f.side = side_a;
  f.cells = cells_a;
  f.cells.lo[da] = side_is_high(side_a) ? na[da] - 1 : 0;
  f.cells.hi[da] = f.cells.lo[da] + 1;
  f.donor = block_b;
  f.to_donor = t;
  return f;
}

std::optional<BlockInterface> match_patches(std::span<const StructuredBlock> blocks, int block_a, Side side_a,
                                            const IndexBox& cells_a, int block_b, Side side_b,
                                            const IndexBox& cells_b, const Vec3& translation,
                                            double relative_tolerance) {
  const auto& na = blocks[std::size_t(block_a)].cells();
  const auto& nb = blocks[std::size_t(block_b)].cells();
  for (const IndexTransform& t : proper_orientations()) {
    std::optional<BlockInterface> f =
        oriented_patch(na, side_a, cells_a, block_a, nb, side_b, cells_b, block_b, t);
    if (!f) continue;
    f->translation = translation;
    if (patch_vertices_match(blocks, *f, relative_tolerance)) return f;
  }
  return std::nullopt;
}

}  // namespace freeflight::grid
