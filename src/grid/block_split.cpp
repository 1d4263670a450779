#include "grid/block_split.hpp"

#include <algorithm>
#include <tuple>

namespace freeflight::grid {

namespace {

void bisect(int parent, const IndexBox& box, std::int64_t max_cells, std::vector<BlockPiece>& out) {
  if (box.count() <= max_cells) {
    out.push_back({parent, box});
    return;
  }
  int dir = -1;
  for (int d = 0; d < 3; ++d)
    if (box.size(d) >= 4 && (dir < 0 || box.size(d) > box.size(dir))) dir = d;
  if (dir < 0) {  // every direction is too thin to cut: keep it whole
    out.push_back({parent, box});
    return;
  }
  IndexBox low = box, high = box;
  low.hi[dir] = high.lo[dir] = box.lo[dir] + box.size(dir) / 2;
  bisect(parent, low, max_cells, out);
  bisect(parent, high, max_cells, out);
}

// The box of the images of the cells of `box` under t.cell.
IndexBox cell_image(const IndexTransform& t, const IndexBox& box) {
  const auto a = t.cell(box.lo);
  const auto b = t.cell({box.hi[0] - 1, box.hi[1] - 1, box.hi[2] - 1});
  IndexBox r;
  for (int e = 0; e < 3; ++e) {
    r.lo[e] = std::min(a[e], b[e]);
    r.hi[e] = std::max(a[e], b[e]) + 1;
  }
  return r;
}

IndexBox intersection(const IndexBox& a, const IndexBox& b) {
  IndexBox r;
  for (int e = 0; e < 3; ++e) {
    r.lo[e] = std::max(a.lo[e], b.lo[e]);
    r.hi[e] = std::min(a.hi[e], b.hi[e]);
  }
  return r;
}

bool touches(const BlockPiece& p, Side side, const std::array<int, 3>& parent_cells) {
  const int d = side_dir(side);
  return side_is_high(side) ? p.cells.hi[d] == parent_cells[d] : p.cells.lo[d] == 0;
}

// The receiver cells of piece p over the parent cells `tangential` (its range along d replaced by p's
// boundary layer on `side`), in p's own indices.
IndexBox local_patch(const BlockPiece& p, Side side, const IndexBox& tangential) {
  const int d = side_dir(side);
  IndexBox r;
  for (int e = 0; e < 3; ++e) {
    r.lo[e] = tangential.lo[e] - p.cells.lo[e];
    r.hi[e] = tangential.hi[e] - p.cells.lo[e];
  }
  r.lo[d] = side_is_high(side) ? p.cells.size(d) - 1 : 0;
  r.hi[d] = r.lo[d] + 1;
  return r;
}

// t between parents, seen between pieces: local vertex a of p is parent vertex a + p.lo, whose image
// minus q.lo is q's local vertex.
IndexTransform between_pieces(const IndexTransform& t, const BlockPiece& p, const BlockPiece& q) {
  IndexTransform r = t;
  for (int e = 0; e < 3; ++e)
    r.offset[t.axis[e]] = t.offset[t.axis[e]] + t.sign[e] * p.cells.lo[e] - q.cells.lo[t.axis[e]];
  return r;
}

}  // namespace

std::vector<BlockPiece> split_blocks(std::span<const std::array<int, 3>> cells, std::int64_t max_cells) {
  std::vector<BlockPiece> out;
  for (std::size_t b = 0; b < cells.size(); ++b) {
    const IndexBox whole{{0, 0, 0}, cells[b]};
    if (max_cells <= 0)
      out.push_back({int(b), whole});
    else
      bisect(int(b), whole, max_cells, out);
  }
  return out;
}

std::vector<BlockInterface> piece_interfaces(std::span<const BlockPiece> pieces,
                                             std::span<const std::array<int, 3>> parent_cells,
                                             std::span<const BlockInterface> parent_interfaces) {
  std::vector<std::vector<int>> of_parent(parent_cells.size());
  for (std::size_t p = 0; p < pieces.size(); ++p)
    of_parent.at(std::size_t(pieces[p].parent)).push_back(int(p));

  std::vector<BlockInterface> out;
  // Cut planes: p's high face along d against q's low face.
  for (const auto& group : of_parent)
    for (int p : group)
      for (int q : group)
        for (int d = 0; d < 3; ++d) {
          const BlockPiece& a = pieces[std::size_t(p)];
          const BlockPiece& b = pieces[std::size_t(q)];
          if (a.cells.hi[d] != b.cells.lo[d]) continue;
          IndexBox shared = intersection(a.cells, b.cells);
          shared.lo[d] = a.cells.hi[d] - 1;
          shared.hi[d] = a.cells.hi[d];
          if (shared.count() == 0) continue;
          BlockInterface f;
          f.block = p;
          f.side = side_of(d, true);
          f.cells = local_patch(a, f.side, shared);
          f.donor = q;
          f.to_donor = between_pieces(IndexTransform{}, a, b);
          f.origin = "split";
          out.push_back(f);
          out.push_back(reversed(f));
        }

  // Parent interfaces: each receiver piece's part of the patch, cut where the first ghost layer's image
  // passes from one donor piece to the next.
  for (const BlockInterface& e : parent_interfaces) {
    const std::array<int, 3>& na = parent_cells[std::size_t(e.block)];
    const int d = side_dir(e.side);
    for (int p : of_parent[std::size_t(e.block)]) {
      const BlockPiece& a = pieces[std::size_t(p)];
      if (!touches(a, e.side, na)) continue;
      IndexBox ghost = intersection(e.cells, a.cells);
      ghost.lo[d] = side_is_high(e.side) ? na[d] : -1;
      ghost.hi[d] = ghost.lo[d] + 1;
      if (ghost.count() == 0) continue;
      const IndexBox image = cell_image(e.to_donor, ghost);
      for (int q : of_parent.at(std::size_t(e.donor))) {
        const BlockPiece& b = pieces[std::size_t(q)];
        const IndexBox part = intersection(image, b.cells);
        if (part.count() == 0) continue;
        BlockInterface f = e;
        f.block = p;
        f.donor = q;
        f.cells = local_patch(a, e.side, cell_image(e.to_donor.inverse(), part));
        f.to_donor = between_pieces(e.to_donor, a, b);
        out.push_back(f);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const BlockInterface& p, const BlockInterface& q) {
    return std::make_tuple(p.block, static_cast<int>(p.side), p.cells.lo[2], p.cells.lo[1], p.cells.lo[0],
                           p.donor) < std::make_tuple(q.block, static_cast<int>(q.side), q.cells.lo[2],
                                                      q.cells.lo[1], q.cells.lo[0], q.donor);
  });
  return out;
}

std::optional<IndexBox> clip_to_piece(Side side, const IndexBox& region_cells, const BlockPiece& piece,
                                      const std::array<int, 3>& parent_cells) {
  if (!touches(piece, side, parent_cells)) return std::nullopt;
  const int d = side_dir(side);
  IndexBox shared = intersection(region_cells, piece.cells);
  shared.lo[d] = piece.cells.lo[d];
  shared.hi[d] = piece.cells.hi[d];
  if (shared.count() == 0) return std::nullopt;
  return local_patch(piece, side, shared);
}

}  // namespace freeflight::grid
