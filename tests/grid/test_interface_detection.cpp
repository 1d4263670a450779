#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "grid/derived_block.hpp"
#include "grid/generators.hpp"
#include "grid/interface_detection.hpp"
#include "mapped_block.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {

using Index3 = std::array<int, 3>;

auto entry_key(const BlockInterface& f) {
  return std::make_tuple(f.block, static_cast<int>(f.side), f.cells.lo, f.cells.hi, f.donor, f.to_donor.axis,
                         f.to_donor.sign, f.to_donor.offset);
}
std::vector<BlockInterface> sorted(std::vector<BlockInterface> v) {
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return entry_key(a) < entry_key(b); });
  return v;
}
void expect_same_entries(const std::vector<BlockInterface>& found,
                         const std::vector<BlockInterface>& expected) {
  const auto f = sorted(found), e = sorted(expected);
  ASSERT_EQ(f.size(), e.size());
  for (std::size_t n = 0; n < f.size(); ++n) EXPECT_EQ(entry_key(f[n]), entry_key(e[n])) << "entry " << n;
}

// Every face vertex of every entry's patch lies where its image in the donor lies (within `tol`).
void expect_vertices_match(std::span<const StructuredBlock> blocks,
                           const std::vector<BlockInterface>& entries, double tol) {
  for (const auto& f : entries) {
    const int d = side_dir(f.side);
    IndexBox v = f.cells;
    for (int e = 0; e < 3; ++e) v.hi[e] += 1;
    v.lo[d] = side_is_high(f.side) ? f.cells.hi[d] : 0;
    v.hi[d] = v.lo[d] + 1;
    for_each_index(v, [&](int i, int j, int k) {
      const auto g = f.to_donor.vertex({i, j, k});
      const Vec3 a = blocks[std::size_t(f.block)].vertex(i, j, k);
      const Vec3 b = blocks[std::size_t(f.donor)].vertex(g[0], g[1], g[2]);
      EXPECT_LE(norm(a - b), tol) << "entry " << f.block << " -> " << f.donor;
    });
  }
}

// A smooth, non-affine grid of the unit box's neighbourhood, so that no two vertices coincide by accident.
StructuredBlock wavy_parent(Index3 cells) {
  return grid::testing::mapped_block(cells, [&](int i, int j, int k) {
    const double x = double(i) / cells[0], y = double(j) / cells[1], z = double(k) / cells[2];
    return Vec3{x + 0.05 * std::sin(3 * y + 2 * z), 0.8 * y + 0.04 * std::sin(2 * x + z),
                0.6 * z + 0.1 * x * y};
  });
}

// The interfaces of pieces cut from one parent, from the boxes alone: every pair of touching pieces
// gives its shared face both ways, with a pure offset.
std::vector<BlockInterface> cut_interfaces(const std::vector<IndexBox>& boxes) {
  std::vector<BlockInterface> out;
  for (std::size_t p = 0; p < boxes.size(); ++p)
    for (std::size_t q = 0; q < boxes.size(); ++q)
      for (int d = 0; d < 3; ++d) {
        const IndexBox& a = boxes[p];
        const IndexBox& b = boxes[q];
        if (a.hi[d] != b.lo[d]) continue;
        IndexBox s;
        for (int e = 0; e < 3; ++e) {
          s.lo[e] = std::max(a.lo[e], b.lo[e]) - a.lo[e];
          s.hi[e] = std::min(a.hi[e], b.hi[e]) - a.lo[e];
        }
        s.lo[d] = a.size(d) - 1;
        s.hi[d] = a.size(d);
        if (s.count() == 0) continue;
        BlockInterface f;
        f.block = int(p);
        f.side = side_of(d, true);
        f.cells = s;
        f.donor = int(q);
        for (int e = 0; e < 3; ++e) f.to_donor.offset[e] = a.lo[e] - b.lo[e];
        out.push_back(f);
        out.push_back(reversed(f));
      }
  return out;
}

// The same entries after block r was reoriented by m (its old vertex indices -> new).
std::vector<BlockInterface> after_reorientation(std::vector<BlockInterface> entries, int r,
                                                const IndexTransform& m) {
  for (auto& f : entries) {
    if (f.block == r) {
      const BlockInterface old = f;
      const auto a = m.cell(old.cells.lo);
      const auto b = m.cell({old.cells.hi[0] - 1, old.cells.hi[1] - 1, old.cells.hi[2] - 1});
      for (int e = 0; e < 3; ++e) {
        f.cells.lo[e] = std::min(a[e], b[e]);
        f.cells.hi[e] = std::max(a[e], b[e]) + 1;
      }
      const int d = side_dir(old.side);
      f.side = side_of(m.axis[d], side_is_high(old.side) == (m.sign[d] > 0));
      f.to_donor = compose(m.inverse(), f.to_donor);
    }
    if (f.donor == r) f.to_donor = compose(f.to_donor, m);
  }
  return entries;
}

struct Layout {
  const char* name;
  Index3 cells;
  std::vector<IndexBox> boxes;
};

std::vector<Layout> layouts() {
  return {
      {"two", {6, 4, 4}, {{{0, 0, 0}, {3, 4, 4}}, {{3, 0, 0}, {6, 4, 4}}}},
      // A's imax face meets B and C (a T-junction): two patches on one face.
      {"tee", {6, 4, 4}, {{{0, 0, 0}, {3, 4, 4}}, {{3, 0, 0}, {6, 2, 4}}, {{3, 2, 0}, {6, 4, 4}}}},
      // Staggered bricks: every face meets parts of two others.
      {"bricks",
       {6, 6, 2},
       {{{0, 0, 0}, {4, 3, 2}}, {{4, 0, 0}, {6, 3, 2}}, {{0, 3, 0}, {2, 6, 2}}, {{2, 3, 0}, {6, 6, 2}}}},
      {"five",
       {4, 4, 6},
       {{{0, 0, 0}, {2, 2, 6}},
        {{2, 0, 0}, {4, 2, 3}},
        {{2, 0, 3}, {4, 2, 6}},
        {{0, 2, 0}, {4, 4, 2}},
        {{0, 2, 2}, {4, 4, 6}}}},
      {"octants",
       {4, 4, 4},
       {{{0, 0, 0}, {2, 2, 2}},
        {{2, 0, 0}, {4, 2, 2}},
        {{0, 2, 0}, {2, 4, 2}},
        {{2, 2, 0}, {4, 4, 2}},
        {{0, 0, 2}, {2, 2, 4}},
        {{2, 0, 2}, {4, 2, 4}},
        {{0, 2, 2}, {2, 4, 4}},
        {{2, 2, 2}, {4, 4, 4}}}},
  };
}

}  // namespace

TEST(InterfaceDetection, PiecesOfABoxInEveryOrientation) {
  for (const Layout& layout : layouts()) {
    const StructuredBlock parent = wavy_parent(layout.cells);
    std::vector<StructuredBlock> pieces;
    for (std::size_t p = 0; p < layout.boxes.size(); ++p)
      pieces.push_back(extract_cells(parent, layout.boxes[p], "piece", int(p)));
    const auto plain = cut_interfaces(layout.boxes);
    const int r = int(layout.boxes.size()) - 1;  // the piece that gets turned
    for (const IndexTransform& t : proper_orientations()) {
      SCOPED_TRACE(::testing::Message() << layout.name << " with the last piece turned by [" << t.cgns_code(0)
                                        << ", " << t.cgns_code(1) << ", " << t.cgns_code(2) << "]");
      std::vector<StructuredBlock> blocks = pieces;
      blocks[std::size_t(r)] = reoriented(pieces[std::size_t(r)], t);
      const auto found = find_interfaces(blocks, nullptr, 1e-6);
      expect_same_entries(found, after_reorientation(plain, r, anchored(t, pieces[std::size_t(r)].cells())));
      expect_vertices_match(blocks, found, 0.0);  // pieces share the parent's vertices bit for bit
      for (const auto& f : found) {
        EXPECT_TRUE(f.to_donor.proper());
        EXPECT_EQ(f.origin, "automatic");
      }
    }
  }
}

TEST(InterfaceDetection, PartialOverlapOfTwoFaces) {
  // A is the unit cube, B a cube of the same spacing shifted up by half: only the upper half of A's imax
  // face (j = 2..4 of 4) meets the lower half of B's imin face.
  auto cube = [](double y0) {
    return grid::testing::mapped_block({4, 4, 2}, [=](int i, int j, int k) {
      return Vec3{0.25 * i, y0 + 0.25 * j, 0.5 * k};
    });
  };
  std::vector<StructuredBlock> blocks{cube(0.0), cube(0.5)};
  for (int i = 0; i <= 4; ++i)  // B sits at x = 1..2
    for (int j = -2; j <= 6; ++j)
      for (int k = -2; k <= 4; ++k) {
        Vec3 x = blocks[1].vertex(i, j, k);
        x.x += 1.0;
        blocks[1].set_vertex(i, j, k, x);
      }
  const auto found = find_interfaces(blocks, nullptr, 1e-6);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].block, 0);
  EXPECT_EQ(found[0].side, Side::imax);
  EXPECT_EQ(found[0].cells, (IndexBox{{3, 2, 0}, {4, 4, 2}}));
  EXPECT_EQ(found[0].to_donor, (IndexTransform{{0, 1, 2}, {1, 1, 1}, {-4, -2, 0}}));
  EXPECT_EQ(found[1].block, 1);
  EXPECT_EQ(found[1].side, Side::imin);
  EXPECT_EQ(found[1].cells, (IndexBox{{0, 0, 0}, {1, 2, 2}}));
  EXPECT_EQ(found[1].donor, 0);
}

TEST(InterfaceDetection, ContactAlongAnEdgeOnlyGivesNothing) {
  // Two cubes touching along the line x = 1, y = 1: their faces share vertices but no cell face.
  std::vector<StructuredBlock> blocks{grid::testing::mapped_block({2, 2, 2},
                                                                  [](int i, int j, int k) {
                                                                    return Vec3{0.5 * i, 0.5 * j, 0.5 * k};
                                                                  }),
                                      grid::testing::mapped_block({2, 2, 2}, [](int i, int j, int k) {
                                        return Vec3{1 + 0.5 * i, 1 + 0.5 * j, 0.5 * k};
                                      })};
  EXPECT_TRUE(find_interfaces(blocks, nullptr, 1e-6).empty());
}

TEST(InterfaceDetection, ToleranceIsRelativeToTheLocalEdge) {
  // Two stacked boxes, B's jmin face moved off A's jmax face by a fraction of the smallest edge there
  // (0.01: the wall spacing of a clustered j direction).
  auto pair = [](double shift) {
    BoxParams a;
    a.lo = {0, 0, 0};
    a.hi = {1, 1, 1};
    a.cells = {3, 4, 2};
    a.clustering[1] = {ClusterEnd::high, 0.01};
    BoxParams b = a;
    b.lo.y = 1;
    b.hi.y = 2;
    b.clustering[1] = {ClusterEnd::low, 0.01};
    std::vector<StructuredBlock> blocks{make_box(a), make_box(b)};
    for (int k = 0; k <= 2; ++k)
      for (int i = 0; i <= 3; ++i) {
        Vec3 x = blocks[1].vertex(i, 0, k);
        x.x += shift;
        blocks[1].set_vertex(i, 0, k, x);
      }
    return blocks;
  };
  // The smallest edge at those vertices is the first j spacing, 0.01 (the i and k edges are 1/3, 1/2).
  const double h = 0.01, rel = 1e-6;
  EXPECT_EQ(find_interfaces(pair(0.0), nullptr, rel).size(), 2u);
  EXPECT_EQ(find_interfaces(pair(0.9 * rel * h), nullptr, rel).size(), 2u);
  EXPECT_EQ(find_interfaces(pair(1.1 * rel * h), nullptr, rel).size(), 0u);
  EXPECT_EQ(find_interfaces(pair(1e-5), nullptr, 1e-2).size(), 2u);  // a looser tolerance joins it again
  EXPECT_THROW(find_interfaces(pair(0.0), nullptr, -1.0), std::invalid_argument);
}

TEST(InterfaceDetection, MaskedFacesAreNotJoined) {
  // A thin plate: two boxes stacked at y = 1 whose touching faces are walls in the deck.
  std::vector<StructuredBlock> blocks{grid::testing::mapped_block({4, 2, 2},
                                                                  [](int i, int j, int k) {
                                                                    return Vec3{0.25 * i, 0.5 * j, 0.5 * k};
                                                                  }),
                                      grid::testing::mapped_block({4, 2, 2}, [](int i, int j, int k) {
                                        return Vec3{0.25 * i, 1 + 0.5 * j, 0.5 * k};
                                      })};
  ASSERT_EQ(find_interfaces(blocks, nullptr, 1e-6).size(), 2u);
  const std::array<Index3, 2> sizes{blocks[0].cells(), blocks[1].cells()};
  FaceMasks walls(sizes);
  EXPECT_EQ(find_interfaces(blocks, &walls, 1e-6).size(), 2u);  // nothing excluded yet
  walls.exclude(0, Side::jmax, {{0, 0, 0}, {4, 2, 2}});
  EXPECT_TRUE(find_interfaces(blocks, &walls, 1e-6).empty());
  // A wall over half of B's face only: the other half is joined.
  FaceMasks half(sizes);
  half.exclude(1, Side::jmin, {{0, 0, 0}, {2, 1, 2}});
  EXPECT_FALSE(half.available(1, Side::jmin, {1, 0, 1}));
  EXPECT_TRUE(half.available(1, Side::jmin, {2, 0, 1}));
  EXPECT_TRUE(half.available(1, Side::jmax, {1, 1, 1}));
  const auto found = find_interfaces(blocks, &half, 1e-6);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].cells, (IndexBox{{2, 1, 0}, {4, 2, 2}}));
  EXPECT_EQ(found[1].cells, (IndexBox{{2, 0, 0}, {4, 1, 2}}));
}

TEST(InterfaceDetection, CGridWakeCutJoinsAFaceToItself) {
  // A C-grid opening towards +x around a body shrunk to the point (1, 0): the lower wake (i = 0..2) runs
  // from x = 3 to 1 on y = -j, the middle (i = 2..6) turns around the point on circles of radius j, the
  // upper wake (i = 6..8) runs back out on y = +j. The jmin face folds onto itself in the wake (cells 0, 1
  // against 7, 6: i -> 8 - i, j -> -j); its middle is collapsed to the point and joins nothing.
  const double pi = std::numbers::pi;
  const auto b = grid::testing::mapped_block({8, 3, 1}, [&](int i, int j, int k) {
    const double z = 0.5 * k;
    if (i <= 2) return Vec3{3.0 - i, -1.0 * j, z};
    if (i >= 6) return Vec3{double(i) - 5.0, 1.0 * j, z};
    const double theta = pi * (i - 4) / 4;
    return Vec3{1.0 - j * std::cos(theta), j * std::sin(theta), z};
  });
  const std::vector<StructuredBlock> blocks{b};
  const auto found = find_interfaces(blocks, nullptr, 1e-6);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].side, Side::jmin);
  EXPECT_EQ(found[0].cells, (IndexBox{{0, 0, 0}, {2, 1, 1}}));
  EXPECT_EQ(found[0].to_donor, (IndexTransform{{0, 1, 2}, {-1, -1, 1}, {8, 0, 0}}));
  EXPECT_EQ(found[1].side, Side::jmin);
  EXPECT_EQ(found[1].cells, (IndexBox{{6, 0, 0}, {8, 1, 1}}));
  EXPECT_EQ(found[1].donor, 0);
  expect_vertices_match(blocks, found, 1e-15);
}

TEST(InterfaceDetection, AMirroredNeighbourIsNotJoined) {
  // B beyond A's imax face with its k direction reversed: left-handed, so the faces coincide only under an
  // improper transform, which no two right-handed blocks can have.
  std::vector<StructuredBlock> blocks{grid::testing::mapped_block({2, 2, 2},
                                                                  [](int i, int j, int k) {
                                                                    return Vec3{0.5 * i, 0.5 * j, 0.5 * k};
                                                                  }),
                                      grid::testing::mapped_block({2, 2, 2}, [](int i, int j, int k) {
                                        return Vec3{1 + 0.5 * i, 0.5 * j, 1 - 0.5 * k};
                                      })};
  EXPECT_TRUE(find_interfaces(blocks, nullptr, 1e-6).empty());
  for (int k = 0; k <= 2; ++k)  // the same B, right-handed again (i reversed too): joined
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 2; ++i) blocks[1].set_vertex(i, j, k, Vec3{2 - 0.5 * i, 0.5 * j, 1 - 0.5 * k});
  EXPECT_EQ(find_interfaces(blocks, nullptr, 1e-6).size(), 2u);
}
