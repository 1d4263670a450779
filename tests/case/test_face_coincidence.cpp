// The open face cells that `check` counts as joined by automatic connection.
#include <gtest/gtest.h>

#include <algorithm>

#include "case/face_coincidence.hpp"
#include "grid/generators.hpp"

using namespace freeflight;
using namespace freeflight::deck;
using flow::Side;

namespace {

grid::StructuredBlock box(double x0, std::array<int, 3> cells) {
  grid::BoxParams p;
  p.lo = {x0, 0, 0};
  p.hi = {x0 + 1, 1, 1};
  p.cells = cells;
  return grid::make_box(p);
}

// The open faces of a block with only `open_sides` open.
std::array<OpenFace, 6> only_open(std::array<int, 3> n, std::vector<Side> open_sides) {
  std::vector<flow::BoundaryRegion> r;
  for (int s = 0; s < 6; ++s) {
    const auto side = static_cast<Side>(s);
    if (std::find(open_sides.begin(), open_sides.end(), side) != open_sides.end()) continue;
    flow::BoundaryRegion x;
    x.side = side;
    x.cells = IndexBox{{0, 0, 0}, n};
    r.push_back(x);
  }
  return open_faces(n, r);
}

}  // namespace

TEST(FaceCoincidence, TouchingFacesJoinCellByCellAndOthersStayOpen) {
  const std::vector<grid::StructuredBlock> g{box(0.0, {2, 2, 2}), box(1.0, {2, 2, 2})};
  const std::vector<std::array<OpenFace, 6>> open{only_open({2, 2, 2}, {Side::imax, Side::jmin}),
                                                  only_open({2, 2, 2}, {Side::imin})};
  const auto joined = coincident_open_cells(g, open, 1e-6);
  ASSERT_EQ(joined.size(), 2u);
  ASSERT_EQ(joined[0].size(), 4u);  // a's imax, not its jmin
  ASSERT_EQ(joined[1].size(), 4u);
  for (const grid::BlockInterface& e : joined[0]) {
    EXPECT_EQ(e.side, Side::imax);
    EXPECT_EQ(e.origin, "automatic");
    EXPECT_EQ(e.cells.hi[1] - e.cells.lo[1], 1);
    EXPECT_EQ(e.cells.hi[2] - e.cells.lo[2], 1);
  }
  for (const grid::BlockInterface& e : joined[1]) EXPECT_EQ(e.side, Side::imin);
  // Together with the conditions they cover a's imax whole: only jmin stays open.
  std::vector<flow::BoundaryRegion> r;
  for (Side s : {Side::imin, Side::jmax, Side::kmin, Side::kmax}) {
    flow::BoundaryRegion x;
    x.side = s;
    x.cells = IndexBox{{0, 0, 0}, {2, 2, 2}};
    r.push_back(x);
  }
  const auto p = find_coverage_problem({2, 2, 2}, r, joined[0]);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->side, Side::jmin);
}

TEST(FaceCoincidence, TheToleranceIsRelativeToTheCellSize) {
  // A gap of 1e-3 between faces of cells 0.5 wide: 2e-3 of the cell.
  const std::vector<grid::StructuredBlock> g{box(0.0, {2, 2, 2}), box(1.001, {2, 2, 2})};
  const std::vector<std::array<OpenFace, 6>> open{only_open({2, 2, 2}, {Side::imax}),
                                                  only_open({2, 2, 2}, {Side::imin})};
  EXPECT_TRUE(coincident_open_cells(g, open, 1e-6)[0].empty());
  EXPECT_TRUE(coincident_open_cells(g, open, 1e-3)[0].empty());
  EXPECT_EQ(coincident_open_cells(g, open, 3e-3)[0].size(), 4u);
}

TEST(FaceCoincidence, FacesOfDifferentCellsDoNotJoin) {
  const std::vector<grid::StructuredBlock> g{box(0.0, {2, 2, 2}), box(1.0, {3, 3, 3})};
  const std::vector<std::array<OpenFace, 6>> open{only_open({2, 2, 2}, {Side::imax}),
                                                  only_open({3, 3, 3}, {Side::imin})};
  const auto joined = coincident_open_cells(g, open, 1e-6);
  EXPECT_TRUE(joined[0].empty());
  EXPECT_TRUE(joined[1].empty());
}

TEST(FaceCoincidence, AFaceWithAConditionIsNeverJoined) {
  // b's imin has a condition: a's imax finds nothing open to join.
  const std::vector<grid::StructuredBlock> g{box(0.0, {2, 2, 2}), box(1.0, {2, 2, 2})};
  const std::vector<std::array<OpenFace, 6>> open{only_open({2, 2, 2}, {Side::imax}),
                                                  only_open({2, 2, 2}, {})};
  EXPECT_TRUE(coincident_open_cells(g, open, 1e-6)[0].empty());
}
