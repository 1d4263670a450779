#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "core/error.hpp"
#include "grid/block_interface.hpp"
#include "grid/index_transform.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {
auto key(const IndexTransform& t) { return std::make_tuple(t.axis, t.sign, t.offset); }
}  // namespace

TEST(IndexTransform, TwentyFourDistinctProperOrientations) {
  const auto all = proper_orientations();
  ASSERT_EQ(all.size(), 24u);
  EXPECT_EQ(all.front(), IndexTransform{});
  std::set<decltype(key(all[0]))> seen;
  for (const auto& t : all) {
    EXPECT_TRUE(t.proper());
    EXPECT_EQ(t.determinant(), 1);
    seen.insert(key(t));
  }
  EXPECT_EQ(seen.size(), 24u);
}

TEST(IndexTransform, DeterminantOfMirrorsAndPermutations) {
  EXPECT_EQ((IndexTransform{{0, 1, 2}, {-1, 1, 1}, {}}).determinant(), -1);
  EXPECT_FALSE((IndexTransform{{0, 1, 2}, {-1, 1, 1}, {}}).proper());
  EXPECT_EQ((IndexTransform{{1, 0, 2}, {1, 1, 1}, {}}).determinant(), -1);  // one swap
  EXPECT_EQ((IndexTransform{{1, 2, 0}, {1, 1, 1}, {}}).determinant(), 1);   // a cycle
  EXPECT_EQ((IndexTransform{{1, 0, 2}, {1, -1, 1}, {}}).determinant(), 1);  // swap and one reversal
  EXPECT_FALSE((IndexTransform{{0, 0, 2}, {1, 1, 1}, {}}).proper());        // not a permutation
}

TEST(IndexTransform, InverseRoundTripsVerticesAndCells) {
  const std::array<int, 3> offset{7, -3, 5};
  for (IndexTransform t : proper_orientations()) {
    t.offset = offset;
    const IndexTransform u = t.inverse();
    EXPECT_EQ(u.inverse(), t);
    EXPECT_TRUE(u.proper());
    for (int k = -2; k <= 3; ++k)
      for (int j = -2; j <= 3; ++j)
        for (int i = -2; i <= 3; ++i) {
          const std::array<int, 3> a{i, j, k};
          EXPECT_EQ(u.vertex(t.vertex(a)), a);
          EXPECT_EQ(t.vertex(u.vertex(a)), a);
          EXPECT_EQ(u.cell(t.cell(a)), a);
          // A cell's image is the box of its corners' images: its lower corner is their minimum.
          std::array<int, 3> lo{1 << 20, 1 << 20, 1 << 20};
          for (int c = 0; c < 8; ++c) {
            const auto v = t.vertex({i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)});
            for (int e = 0; e < 3; ++e) lo[e] = std::min(lo[e], v[e]);
          }
          EXPECT_EQ(t.cell(a), lo);
        }
  }
}

TEST(IndexTransform, FromCgns) {
  // CGNS Transform [-2, -3, 1]: A's i runs along -j of B, A's j along -k, A's k along +i.
  const IndexTransform t = from_cgns({-2, -3, 1}, {4, 0, 2}, {1, 9, 5});
  EXPECT_EQ(t.axis, (std::array<int, 3>{1, 2, 0}));
  EXPECT_EQ(t.sign, (std::array<int, 3>{-1, -1, 1}));
  EXPECT_EQ(t.vertex({4, 0, 2}), (std::array<int, 3>{1, 9, 5}));
  EXPECT_EQ(t.vertex({5, 0, 2}), (std::array<int, 3>{1, 8, 5}));  // +i of A is -j of B
  EXPECT_EQ(t.vertex({4, 1, 2}), (std::array<int, 3>{1, 9, 4}));  // +j of A is -k of B
  EXPECT_EQ(t.vertex({4, 0, 3}), (std::array<int, 3>{2, 9, 5}));  // +k of A is +i of B
  for (int d = 0; d < 3; ++d) EXPECT_EQ(t.cgns_code(d), (std::array<int, 3>{-2, -3, 1})[d]);
  EXPECT_TRUE(t.proper());
  // Every proper orientation survives the trip through its CGNS code.
  for (IndexTransform p : proper_orientations()) {
    p.offset = {2, -1, 4};
    const IndexTransform q =
        from_cgns({p.cgns_code(0), p.cgns_code(1), p.cgns_code(2)}, {3, 5, 7}, p.vertex({3, 5, 7}));
    EXPECT_EQ(q, p);
  }
  EXPECT_FALSE(from_cgns({-2, 3, 1}, {}, {}).proper());  // a mirror is returned, the caller refuses it
  EXPECT_THROW(from_cgns({1, 1, 3}, {}, {}), InputError);
  EXPECT_THROW(from_cgns({0, 2, 3}, {}, {}), InputError);
  EXPECT_THROW(from_cgns({1, 2, 4}, {}, {}), InputError);
}

TEST(BlockInterface, DonorSideGhostLayerAndReversal) {
  // Receiver: block 0 (8 x 6 x 4 cells), imax face, cells j 1..4, k 0..3. Donor block 1 is block 0
  // rotated: A's i along B's -j, A's j along +i, k along k, A's imax plane (i = 8) at B's j = 5 (jmax of a
  // block with 5 cells in j), A's j = 0 at B's i = 2.
  BlockInterface f;
  f.block = 0;
  f.side = Side::imax;
  f.cells = {{7, 1, 0}, {8, 5, 3}};
  f.donor = 1;
  f.to_donor = {{1, 0, 2}, {-1, 1, 1}, {2, 13, 0}};  // b_j = 13 - a_i, b_i = 2 + a_j, b_k = a_k
  f.translation = {0.5, 0, 0};
  f.origin = "deck.toml:3";
  ASSERT_TRUE(f.to_donor.proper());
  EXPECT_EQ(f.to_donor.vertex({8, 0, 0})[1], 5);
  // Out of A along +i is along -j in B: into B from its high j side.
  EXPECT_EQ(donor_side(f), Side::jmax);
  EXPECT_EQ(first_ghost_layer(f), (IndexBox{{8, 1, 0}, {9, 5, 3}}));
  const BlockInterface r = reversed(f);
  EXPECT_EQ(r.block, 1);
  EXPECT_EQ(r.donor, 0);
  EXPECT_EQ(r.side, Side::jmax);
  // A's ghost layer i = 8 is B's boundary layer j = 4 (cells 4..5 of 5), over i = 2 + (1..4) = 3..6.
  EXPECT_EQ(r.cells, (IndexBox{{3, 4, 0}, {7, 5, 3}}));
  EXPECT_EQ(r.translation.x, -0.5);
  EXPECT_EQ(r.origin, f.origin);
  EXPECT_EQ(donor_side(r), Side::imax);
  EXPECT_EQ(reversed(r).cells, f.cells);
  EXPECT_EQ(reversed(r).to_donor, f.to_donor);
  EXPECT_EQ(reversed(r).side, f.side);
  EXPECT_EQ(reversed(r).translation.x, f.translation.x);
  // B's first ghost layer maps onto A's boundary layer under the patch.
  const IndexBox g = first_ghost_layer(r);
  EXPECT_EQ(g, (IndexBox{{3, 5, 0}, {7, 6, 3}}));
  for_each_index(g, [&](int i, int j, int k) {
    const auto a = r.to_donor.cell({i, j, k});
    EXPECT_TRUE(f.cells.contains(a[0], a[1], a[2]));
  });
}

TEST(BlockInterface, ReversalOnLowSidesAndEveryOrientation) {
  // A low-side receiver patch against every face orientation: reversing twice gives it back, and the donor
  // patch is a boundary layer of the donor on donor_side.
  for (IndexTransform t : proper_orientations()) {
    BlockInterface f;
    f.side = Side::jmin;
    f.cells = {{1, 0, 2}, {4, 1, 5}};
    f.donor = 3;
    // Choose the offset so that A's j = 0 plane lands on the donor's plane 0 or 10 of axis[1].
    const int e = t.axis[1];
    t.offset = {20, 20, 20};
    // Out of A along -j moves B's index e by -sign[1]: into B from its high side (plane 10) when sign[1] > 0.
    t.offset[e] = t.sign[1] > 0 ? 10 : 0;
    f.to_donor = t;
    const BlockInterface r = reversed(f);
    EXPECT_EQ(side_dir(r.side), e);
    EXPECT_EQ(side_is_high(r.side), t.sign[1] > 0);
    EXPECT_EQ(r.cells.size(e), 1);
    EXPECT_EQ(r.cells.lo[e], t.sign[1] > 0 ? 9 : 0);
    EXPECT_EQ(r.cells.count(), f.cells.count());
    const BlockInterface back = reversed(r);
    EXPECT_EQ(back.cells, f.cells);
    EXPECT_EQ(back.side, f.side);
    EXPECT_EQ(back.to_donor, f.to_donor);
    EXPECT_EQ(back.block, f.block);
    EXPECT_EQ(back.donor, f.donor);
  }
}

TEST(IndexTransform, ComposeAppliesFirstThenSecond) {
  const auto all = proper_orientations();
  for (std::size_t p = 0; p < all.size(); p += 5)
    for (std::size_t q = 0; q < all.size(); q += 3) {
      IndexTransform f = all[p], s = all[q];
      f.offset = {1, -4, 2};
      s.offset = {-3, 6, 5};
      const IndexTransform c = compose(f, s);
      EXPECT_TRUE(c.proper());
      for (const std::array<int, 3>& a : {std::array<int, 3>{0, 0, 0}, {2, -1, 5}, {-2, 3, 1}}) {
        EXPECT_EQ(c.vertex(a), s.vertex(f.vertex(a)));
        EXPECT_EQ(c.cell(a), s.cell(f.cell(a)));
      }
      EXPECT_EQ(compose(c, s.inverse()), f);
    }
}
