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
            "face imin (i = 1): cells j 7..10, k 1..4 have no boundary condition");
}

TEST(BoundaryCoverage, AFaceWithNoConditionAtAllIsNamed) {
  std::vector<flow::BoundaryRegion> r = whole_faces({6, 5, 4});
  r.erase(r.begin() + 5);  // kmax
  const auto p = find_coverage_problem({6, 5, 4}, r);
  ASSERT_TRUE(p);
  EXPECT_EQ(describe(*p, {6, 5, 4}, {}),
            "face kmax (k = 4): cells i 1..6, j 1..5 have no boundary condition");
}

TEST(BoundaryCoverage, AnOverlapNamesBothRegionsAndTheirCommonCells) {
  std::vector<flow::BoundaryRegion> r = whole_faces({20, 10, 2});
  r.push_back(region(Side::jmax, {15, 10, 1}, {20, 10, 1}));
  const auto p = find_coverage_problem({20, 10, 2}, r);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, CoverageProblem::Kind::covered_twice);
  EXPECT_EQ(p->first, 3u);
  EXPECT_EQ(p->second, 6u);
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
