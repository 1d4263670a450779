#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "grid/block_split.hpp"
#include "grid/derived_block.hpp"
#include "grid/generators.hpp"
#include "grid/interface_detection.hpp"
#include "mapped_block.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {

using Index3 = std::array<int, 3>;

std::vector<Index3> sizes_of(std::span<const StructuredBlock> blocks) {
  std::vector<Index3> out;
  for (const auto& b : blocks) out.push_back(b.cells());
  return out;
}

// How often each face cell of each block is covered, per side.
class Coverage {
 public:
  explicit Coverage(std::span<const Index3> cells) : m_cells(cells.begin(), cells.end()) {
    for (std::size_t b = 0; b < m_cells.size(); ++b)
      for (int s = 0; s < 6; ++s) m_count[{int(b), s}].assign(std::size_t(face(b, s).count()), 0);
  }
  // Adds a region (BoundaryRegion convention) of one face.
  void add(int block, Side side, const IndexBox& cells) {
    const IndexBox f = face(std::size_t(block), static_cast<int>(side));
    for_each_index(f, [&](int i, int j, int k) {
      const int d = side_dir(side);
      std::array<int, 3> c{i, j, k};
      c[d] = cells.lo[d];  // ignored direction
      if (cells.contains(c[0], c[1], c[2])) ++at(block, side, {i, j, k});
    });
  }
  int count(int block, Side side, const Index3& c) const {
    return m_count.at({block, static_cast<int>(side)})[index(std::size_t(block), static_cast<int>(side), c)];
  }
  // Every face cell of every block covered exactly once.
  void expect_exactly_once() const {
    for (std::size_t b = 0; b < m_cells.size(); ++b)
      for (int s = 0; s < 6; ++s)
        for_each_index(face(b, s), [&](int i, int j, int k) {
          EXPECT_EQ(count(int(b), static_cast<Side>(s), {i, j, k}), 1)
              << "block " << b << " side " << s << " cell " << i << " " << j << " " << k;
        });
  }

 private:
  IndexBox face(std::size_t b, int s) const {
    IndexBox f{{0, 0, 0}, m_cells[b]};
    const int d = s / 2;
    f.lo[d] = s % 2 ? m_cells[b][d] - 1 : 0;
    f.hi[d] = f.lo[d] + 1;
    return f;
  }
  std::size_t index(std::size_t b, int s, const Index3& c) const {
    const IndexBox f = face(b, s);
    return std::size_t((c[0] - f.lo[0]) + f.size(0) * ((c[1] - f.lo[1]) + f.size(1) * (c[2] - f.lo[2])));
  }
  int& at(int block, Side side, const Index3& c) {
    return m_count[{block, static_cast<int>(side)}][index(std::size_t(block), static_cast<int>(side), c)];
  }
  std::vector<Index3> m_cells;
  std::map<std::pair<int, int>, std::vector<int>> m_count;
};

auto entry_key(const BlockInterface& f) {
  return std::make_tuple(f.block, static_cast<int>(f.side), f.cells.lo, f.cells.hi, f.donor, f.to_donor.axis,
                         f.to_donor.sign, f.to_donor.offset, f.translation.x, f.translation.y,
                         f.translation.z);
}
std::vector<BlockInterface> sorted(std::vector<BlockInterface> v) {
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return entry_key(a) < entry_key(b); });
  return v;
}

// Each entry's patch face vertices, and the receiver's first layer of ghost vertices beyond them, lie at
// their donor images (plus the translation). Exact for the affine boxes used here: their extrapolated
// ghost vertices are the true continuation.
void expect_geometry_matches(std::span<const StructuredBlock> blocks,
                             const std::vector<BlockInterface>& entries, double tol) {
  for (const auto& f : entries) {
    const int d = side_dir(f.side);
    IndexBox v = f.cells;
    for (int e = 0; e < 3; ++e) v.hi[e] += 1;
    v.lo[d] = side_is_high(f.side) ? f.cells.hi[d] : -1;
    v.hi[d] = v.lo[d] + 2;
    for_each_index(v, [&](int i, int j, int k) {
      const auto g = f.to_donor.vertex({i, j, k});
      const Vec3 a = blocks[std::size_t(f.block)].vertex(i, j, k);
      const Vec3 b = blocks[std::size_t(f.donor)].vertex(g[0], g[1], g[2]) + f.translation;
      EXPECT_LE(norm(a - b), tol) << "piece " << f.block << " side " << int(f.side) << " from " << f.donor;
    });
  }
}

StructuredBlock box(Vec3 lo, Index3 cells, double h, std::string name) {
  return grid::testing::mapped_block(
      cells,
      [&](int i, int j, int k) {
        return lo + Vec3{h * i, h * j, h * k};
      },
      std::move(name));
}

}  // namespace

TEST(SplitBlocks, RecursiveBisectionAlongTheLongestDirection) {
  const std::vector<Index3> one{{8, 4, 2}};
  const auto p = split_blocks(one, 16);
  ASSERT_EQ(p.size(), 4u);  // 8 -> 4 + 4 along i, then each 4 x 4 x 2 along i (ties: lowest direction)
  for (int n = 0; n < 4; ++n) {
    EXPECT_EQ(p[std::size_t(n)].parent, 0);
    EXPECT_EQ(p[std::size_t(n)].cells, (IndexBox{{2 * n, 0, 0}, {2 * n + 2, 4, 2}}));
  }
  // 5 x 4: i (5) -> 2 + 3; the 2 x 4 half splits in j; the 3 x 4 half too, into 3 x 2 pieces of 6 cells,
  // more than the limit, which stay: no direction of 4 or more cells is left.
  const std::vector<Index3> odd{{5, 4, 1}};
  const auto q = split_blocks(odd, 5);
  const std::vector<IndexBox> expected{
      {{0, 0, 0}, {2, 2, 1}}, {{0, 2, 0}, {2, 4, 1}}, {{2, 0, 0}, {5, 2, 1}}, {{2, 2, 0}, {5, 4, 1}}};
  ASSERT_EQ(q.size(), expected.size());
  for (std::size_t n = 0; n < q.size(); ++n) EXPECT_EQ(q[n].cells, expected[n]);
  // Too thin to cut anywhere: kept whole.
  const std::vector<Index3> thin{{3, 3, 3}};
  ASSERT_EQ(split_blocks(thin, 1).size(), 1u);
  // No limit: one piece per block.
  const std::vector<Index3> two{{8, 4, 2}, {3, 5, 7}};
  for (std::int64_t limit : {0, -1}) {
    const auto w = split_blocks(two, limit);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_EQ(w[1].parent, 1);
    EXPECT_EQ(w[1].cells, (IndexBox{{0, 0, 0}, {3, 5, 7}}));
  }
}

TEST(SplitBlocks, PiecesTileEachBlockAndDependOnItsSizeAlone) {
  const std::vector<Index3> sizes{{17, 9, 5}, {4, 30, 2}, {64, 64, 64}, {1, 1, 1}, {7, 7, 7}};
  for (std::int64_t limit : {1, 10, 100, 1000, 50000}) {
    const auto all = split_blocks(sizes, limit);
    for (std::size_t b = 0; b < sizes.size(); ++b) {
      // The same pieces when the block is split alone.
      std::vector<BlockPiece> mine;
      for (const auto& p : all)
        if (p.parent == int(b)) mine.push_back(p);
      const auto alone = split_blocks(std::span(&sizes[b], 1), limit);
      ASSERT_EQ(alone.size(), mine.size());
      std::vector<int> cover(std::size_t(sizes[b][0]) * sizes[b][1] * sizes[b][2], 0);
      for (std::size_t n = 0; n < mine.size(); ++n) {
        EXPECT_EQ(alone[n].cells, mine[n].cells);
        const IndexBox& c = mine[n].cells;
        for (int d = 0; d < 3; ++d) EXPECT_TRUE(c.size(d) == sizes[b][d] || c.size(d) >= 2);
        // Over the limit only when it cannot be cut: every direction shorter than 4.
        if (c.count() > limit) {
          for (int d = 0; d < 3; ++d) EXPECT_LT(c.size(d), 4);
        }
        for_each_index(c, [&](int i, int j, int k) {
          ++cover[std::size_t(i) +
                  std::size_t(sizes[b][0]) * (std::size_t(j) + std::size_t(sizes[b][1]) * k)];
        });
      }
      EXPECT_TRUE(std::all_of(cover.begin(), cover.end(), [](int n) { return n == 1; }));
    }
    // Blocks in order, each parent's pieces together.
    for (std::size_t n = 1; n < all.size(); ++n) EXPECT_LE(all[n - 1].parent, all[n].parent);
  }
}

TEST(SplitBlocks, SixPiecesWithAStraightAndARotatedNeighbourAndAPeriodicPair) {
  // A (10 x 4 x 2 cells of size 0.25) with B beyond its imax face (the same orientation) and C beyond its
  // jmax face (turned: C's indices run along A's -j, +k, -i, say), A periodic in z (kmin <- kmax).
  const double h = 0.25;
  std::vector<StructuredBlock> parents{box({0, 0, 0}, {10, 4, 2}, h, "A"),
                                       box({2.5, 0, 0}, {4, 4, 2}, h, "B"),
                                       box({0, 1, 0}, {10, 3, 2}, h, "C")};
  const IndexTransform turn{{2, 0, 1}, {-1, 1, -1}, {}};
  ASSERT_TRUE(turn.proper());
  parents[2] = reoriented(parents[2], turn);
  std::vector<BlockInterface> parent_ifaces = find_interfaces(parents, nullptr, 1e-9);
  ASSERT_EQ(parent_ifaces.size(), 4u);  // A-B and A-C, both ways
  BlockInterface periodic;
  periodic.block = 0;
  periodic.side = Side::kmin;
  periodic.cells = {{0, 0, 0}, {10, 4, 1}};
  periodic.donor = 0;
  periodic.to_donor.offset = {0, 0, 2};
  periodic.translation = {0, 0, -2 * h};
  periodic.origin = "deck.toml:7";
  parent_ifaces.push_back(periodic);
  parent_ifaces.push_back(reversed(periodic));
  const auto parent_sizes = sizes_of(parents);
  expect_geometry_matches(parents, parent_ifaces, 1e-14);

  // Boundary conditions on every parent face no interface covers.
  Coverage parent_cover(parent_sizes);
  for (const auto& f : parent_ifaces) parent_cover.add(f.block, f.side, f.cells);
  std::vector<std::tuple<int, Side, IndexBox>> regions;
  for (int b = 0; b < 3; ++b)
    for (int s = 0; s < 6; ++s) {
      const Side side = static_cast<Side>(s);
      const Index3 n = parent_sizes[std::size_t(b)];
      const Index3 corner{side == Side::imax ? n[0] - 1 : 0, side == Side::jmax ? n[1] - 1 : 0,
                          side == Side::kmax ? n[2] - 1 : 0};
      if (parent_cover.count(b, side, corner) == 0) {
        regions.emplace_back(b, side, IndexBox{{0, 0, 0}, n});
        parent_cover.add(b, side, IndexBox{{0, 0, 0}, n});
      }
    }
  parent_cover.expect_exactly_once();

  const auto pieces = split_blocks(parent_sizes, 20);
  ASSERT_EQ(std::count_if(pieces.begin(), pieces.end(), [](const BlockPiece& p) { return p.parent == 0; }),
            6);
  std::vector<StructuredBlock> blocks;
  for (std::size_t p = 0; p < pieces.size(); ++p)
    blocks.push_back(extract_cells(parents[std::size_t(pieces[p].parent)], pieces[p].cells, "piece", int(p)));
  const auto entries = piece_interfaces(pieces, parent_sizes, parent_ifaces);

  // Every piece face covered exactly once by piece interfaces and clipped boundary regions.
  Coverage cover(sizes_of(blocks));
  for (const auto& f : entries) cover.add(f.block, f.side, f.cells);
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (const auto& [b, side, cells] : regions)
      if (b == pieces[p].parent)
        if (auto local = clip_to_piece(side, cells, pieces[p], parent_sizes[std::size_t(b)]))
          cover.add(int(p), side, *local);
  cover.expect_exactly_once();

  expect_geometry_matches(blocks, entries, 1e-14);
  // Each entry's other side is there too, and the entries between touching pieces are what detection
  // finds on the pieces as blocks (the periodic pair aside: its faces do not touch).
  std::vector<BlockInterface> touching;
  for (const auto& f : entries) {
    EXPECT_TRUE(f.to_donor.proper());
    const auto r = reversed(f);
    EXPECT_EQ(std::count_if(entries.begin(), entries.end(),
                            [&](const auto& g) { return entry_key(g) == entry_key(r); }),
              1);
    if (f.translation.z == 0.0) touching.push_back(f);
    if (f.translation.z != 0.0) {
      EXPECT_EQ(f.origin, "deck.toml:7");
    }
  }
  const auto found = sorted(find_interfaces(blocks, nullptr, 1e-9));
  touching = sorted(touching);
  ASSERT_EQ(found.size(), touching.size());
  for (std::size_t n = 0; n < found.size(); ++n) EXPECT_EQ(entry_key(found[n]), entry_key(touching[n]));
}

TEST(SplitBlocks, OGridSeamOnPieces) {
  CylinderOGridParams c;
  c.cells = {12, 4, 1};
  c.blocks = 1;
  const std::vector<StructuredBlock> parents{make_cylinder_block(c)};
  const auto seam = find_interfaces(parents, nullptr, 1e-6);
  ASSERT_EQ(seam.size(), 2u);
  const auto sizes = sizes_of(parents);
  const auto pieces = split_blocks(sizes, 12);
  ASSERT_EQ(pieces.size(), 4u);
  std::vector<StructuredBlock> blocks;
  for (std::size_t p = 0; p < pieces.size(); ++p)
    blocks.push_back(extract_cells(parents[0], pieces[p].cells, "piece", int(p)));
  const auto entries = sorted(piece_interfaces(pieces, sizes, seam));
  const auto found = sorted(find_interfaces(blocks, nullptr, 1e-6));
  ASSERT_EQ(found.size(), entries.size());
  for (std::size_t n = 0; n < found.size(); ++n) EXPECT_EQ(entry_key(found[n]), entry_key(entries[n]));
  for (const auto& f : entries) EXPECT_TRUE(f.origin == "split" || f.origin == "automatic");
}

TEST(SplitBlocks, ClipToPiece) {
  const Index3 n{8, 6, 4};
  const BlockPiece p{0, {{4, 0, 2}, {8, 3, 4}}};
  // A region on the parent's imax face, j 2..6: the piece has j 2..3 of it.
  EXPECT_EQ(clip_to_piece(Side::imax, {{7, 2, 0}, {8, 6, 4}}, p, n), (IndexBox{{3, 2, 0}, {4, 3, 2}}));
  // The range along the side's own direction is ignored.
  EXPECT_EQ(clip_to_piece(Side::imax, {{0, 2, 0}, {1, 6, 4}}, p, n), (IndexBox{{3, 2, 0}, {4, 3, 2}}));
  EXPECT_EQ(clip_to_piece(Side::jmin, {{0, 0, 0}, {8, 1, 4}}, p, n), (IndexBox{{0, 0, 0}, {4, 1, 2}}));
  EXPECT_EQ(clip_to_piece(Side::kmax, {{5, 1, 3}, {6, 2, 4}}, p, n), (IndexBox{{1, 1, 1}, {2, 2, 2}}));
  EXPECT_FALSE(clip_to_piece(Side::imin, {{0, 0, 0}, {1, 6, 4}}, p, n));  // the piece is not on imin
  EXPECT_FALSE(clip_to_piece(Side::jmax, {{0, 5, 0}, {8, 6, 4}}, p, n));
  EXPECT_FALSE(clip_to_piece(Side::imax, {{7, 4, 0}, {8, 6, 4}}, p, n));  // on imax, but not its part
}
