#include <gtest/gtest.h>

#include "case/boundary_coverage.hpp"

using namespace freeflight;
using namespace freeflight::deck;
using flow::BcKind;
using flow::Side;

namespace {

// A region on `side` over 1-based inclusive cells lo..hi of the two face directions (the face's own
// direction is set from the side).
flow::BoundaryRegion region(Side side, std::array<int, 3> lo, std::array<int, 3> hi,
                            BcKind kind = BcKind::farfield) {
  flow::BoundaryRegion r;
  r.kind = kind;
  r.side = side;
  for (int d = 0; d < 3; ++d) {
    r.cells.lo[d] = lo[d] - 1;
    r.cells.hi[d] = hi[d];
  }
  return r;
}

// The six faces of a block of `n` cells, each covered whole.
std::vector<flow::BoundaryRegion> whole_faces(std::array<int, 3> n, BcKind kind = BcKind::farfield) {
  std::vector<flow::BoundaryRegion> v;
  for (int s = 0; s < 6; ++s) v.push_back(region(static_cast<Side>(s), {1, 1, 1}, n, kind));
  return v;
}

// An interface receiver entry on `side` over 1-based inclusive cells lo..hi, as region() does.
grid::BlockInterface patch(Side side, std::array<int, 3> lo, std::array<int, 3> hi, std::string origin) {
  grid::BlockInterface f;
  f.side = side;
  for (int d = 0; d < 3; ++d) {
    f.cells.lo[d] = lo[d] - 1;
    f.cells.hi[d] = hi[d];
  }
  f.origin = std::move(origin);
  return f;
}

}  // namespace

TEST(BoundaryCoverage, SixWholeFacesCoverEveryCellOnce) {
  EXPECT_FALSE(find_coverage_problem({5, 4, 3}, whole_faces({5, 4, 3})));
}

TEST(BoundaryCoverage, PeriodicFacesCount) {
  std::vector<flow::BoundaryRegion> r = whole_faces({5, 4, 3});
  r[4].kind = r[5].kind = BcKind::periodic;
  EXPECT_FALSE(find_coverage_problem({5, 4, 3}, r));
}

TEST(BoundaryCoverage, PiecesThatTileAFaceCoverIt) {
  std::vector<flow::BoundaryRegion> r = whole_faces({20, 10, 2});
  r[2] = region(Side::jmin, {1, 1, 1}, {8, 1, 2}, BcKind::symmetry);
  r.push_back(region(Side::jmin, {9, 1, 1}, {20, 1, 2}, BcKind::tangent_wall));
  EXPECT_FALSE(find_coverage_problem({20, 10, 2}, r));
}

TEST(BoundaryCoverage, AnOpenRectangleIsReportedWhole) {
  std::vector<flow::BoundaryRegion> r = whole_faces({20, 10, 4});
  r[0] = region(Side::imin, {1, 1, 1}, {1, 6, 4});  // imin left open for j 7..10, all k
  const auto p = find_coverage_problem({20, 10, 4}, r);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, CoverageProblem::Kind::uncovered);
  EXPECT_EQ(p->side, Side::imin);
  EXPECT_EQ(describe(*p, {20, 10, 4}, {}),
            "face imin (i = 1): cells j 7..10, k 1..4 have no boundary condition or interface");
}

TEST(BoundaryCoverage, AFaceWithNoConditionAtAllIsNamed) {
  std::vector<flow::BoundaryRegion> r = whole_faces({6, 5, 4});
  r.erase(r.begin() + 5);  // kmax
  const auto p = find_coverage_problem({6, 5, 4}, r);
  ASSERT_TRUE(p);
  EXPECT_EQ(describe(*p, {6, 5, 4}, {}),
            "face kmax (k = 4): cells i 1..6, j 1..5 have no boundary condition or interface");
}

TEST(BoundaryCoverage, AnOverlapNamesBothRegionsAndTheirCommonCells) {
  std::vector<flow::BoundaryRegion> r = whole_faces({20, 10, 2});
  r.push_back(region(Side::jmax, {15, 10, 1}, {20, 10, 1}));
  const auto p = find_coverage_problem({20, 10, 2}, r);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, CoverageProblem::Kind::covered_twice);
  EXPECT_EQ(p->first, (CoverItem{CoverItem::Source::region, 3}));
  EXPECT_EQ(p->second, (CoverItem{CoverItem::Source::region, 6}));
  std::vector<std::string> where(7, "");
  where[3] = "a.toml:20";
  where[6] = "a.toml:41";
  EXPECT_EQ(describe(*p, {20, 10, 2}, where),
            "face jmax (j = 10): cells i 15..20, k 1..1 are covered twice: by regions 4 (a.toml:20) and 7 "
            "(a.toml:41)");
}

TEST(BoundaryCoverage, AGapIsReportedBeforeAnOverlapOnALaterFace) {
  std::vector<flow::BoundaryRegion> r = whole_faces({4, 4, 4});
  r.push_back(region(Side::imin, {1, 1, 1}, {1, 1, 1}));  // overlap on imin
  r[5] = region(Side::kmax, {1, 1, 4}, {4, 3, 4});        // gap on kmax
  const auto p = find_coverage_problem({4, 4, 4}, r);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, CoverageProblem::Kind::uncovered);
  EXPECT_EQ(p->side, Side::kmax);
}

TEST(BoundaryCoverage, AnInterfaceCoversWhatNoConditionDoes) {
  // Block of 8 x 4 x 2: imax joined to another block for j 1..2, far field for j 3..4.
  std::vector<flow::BoundaryRegion> r = whole_faces({8, 4, 2});
  r[1] = region(Side::imax, {8, 3, 1}, {8, 4, 2});
  const std::vector<grid::BlockInterface> f{patch(Side::imax, {8, 1, 1}, {8, 2, 2}, "a.toml:40")};
  EXPECT_FALSE(find_coverage_problem({8, 4, 2}, r, f));
  // Without the interface the same face is open where it would be.
  const auto p = find_coverage_problem({8, 4, 2}, r);
  ASSERT_TRUE(p);
  EXPECT_EQ(describe(*p, {8, 4, 2}, {}),
            "face imax (i = 8): cells j 1..2, k 1..2 have no boundary condition or interface");
}

TEST(BoundaryCoverage, AConditionAndAnInterfaceOnTheSameCellsAreNamedBoth) {
  std::vector<flow::BoundaryRegion> r = whole_faces({8, 4, 2});  // imax has a far field on all of it
  const std::vector<grid::BlockInterface> f{patch(Side::imax, {8, 1, 1}, {8, 2, 2}, "a.toml:40")};
  const auto p = find_coverage_problem({8, 4, 2}, r, f);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, CoverageProblem::Kind::covered_twice);
  EXPECT_EQ(p->first, (CoverItem{CoverItem::Source::region, 1}));
  EXPECT_EQ(p->second, (CoverItem{CoverItem::Source::interface, 0}));
  const std::vector<std::string> where{"a.toml:10", "a.toml:13"};
  EXPECT_EQ(describe(*p, {8, 4, 2}, where, f),
            "face imax (i = 8): cells j 1..2, k 1..2 are covered twice: by region 2 (a.toml:13) and the "
            "interface of a.toml:40");
}

TEST(BoundaryCoverage, TwoInterfacesOnTheSameCellsAreNamedBoth) {
  std::vector<flow::BoundaryRegion> r = whole_faces({8, 4, 2});
  r.erase(r.begin());  // imin: only interfaces
  const std::vector<grid::BlockInterface> f{patch(Side::imin, {1, 1, 1}, {1, 4, 2}, "a.toml:40"),
                                            patch(Side::imin, {1, 3, 2}, {1, 4, 2}, "automatic")};
  const auto p = find_coverage_problem({8, 4, 2}, r, f);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, CoverageProblem::Kind::covered_twice);
  EXPECT_EQ(p->second, (CoverItem{CoverItem::Source::interface, 1}));
  EXPECT_EQ(describe(*p, {8, 4, 2}, {}, f),
            "face imin (i = 1): cells j 3..4, k 2..2 are covered twice: by the interface of a.toml:40 and an "
            "automatic interface");
}

TEST(BoundaryCoverage, AFaceOfInterfacesOnlyIsCovered) {
  // An O-grid seam: imin and imax joined to each other, whole.
  std::vector<flow::BoundaryRegion> r = whole_faces({8, 4, 2});
  r.erase(r.begin(), r.begin() + 2);
  const std::vector<grid::BlockInterface> f{patch(Side::imin, {1, 1, 1}, {1, 4, 2}, "automatic"),
                                            patch(Side::imax, {8, 1, 1}, {8, 4, 2}, "automatic")};
  EXPECT_FALSE(find_coverage_problem({8, 4, 2}, r, f));
  EXPECT_TRUE(find_coverage_problem({8, 4, 2}, r, {f[0]}));
}

TEST(BoundaryCoverage, TheTwiceCoveredSearchLooksPastOpenFaces) {
  std::vector<flow::BoundaryRegion> r = whole_faces({4, 4, 4});
  r.erase(r.begin());                                     // imin open: automatic connection may join it
  r.push_back(region(Side::kmax, {2, 2, 4}, {3, 3, 4}));  // kmax covered twice there
  const auto all = find_coverage_problem({4, 4, 4}, r);
  ASSERT_TRUE(all);
  EXPECT_EQ(all->kind, CoverageProblem::Kind::uncovered);
  const auto p = find_covered_twice({4, 4, 4}, r);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->side, Side::kmax);
  EXPECT_EQ(p->lo, (std::array<int, 2>{2, 2}));
  EXPECT_EQ(p->hi, (std::array<int, 2>{3, 3}));
}

TEST(BoundaryCoverage, OpenFacesAreWhatNothingCovers) {
  std::vector<flow::BoundaryRegion> r = whole_faces({4, 3, 2});
  r[2] = region(Side::jmin, {1, 1, 1}, {2, 1, 2});  // jmin open for i 3..4
  const std::vector<grid::BlockInterface> f{patch(Side::jmin, {3, 1, 1}, {3, 1, 1}, "a.toml:9")};
  const std::array<OpenFace, 6> o = open_faces({4, 3, 2}, r, f);
  for (int s = 0; s < 6; ++s) EXPECT_EQ(o[std::size_t(s)].any(), s == int(Side::jmin)) << s;
  const OpenFace& j = o[std::size_t(Side::jmin)];
  EXPECT_EQ(j.dirs, (std::array<int, 2>{0, 2}));
  ASSERT_EQ(j.na, 4);
  ASSERT_EQ(j.nb, 2);
  // a = i fastest, b = k: open are (i 3, k 2) and (i 4, k 1..2).
  EXPECT_EQ(j.open, (std::vector<char>{0, 0, 0, 1, 0, 0, 1, 1}));
}
