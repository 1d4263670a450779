// The fringe marks' decisions kept between assemblies (overset/fringe_marking.hpp KeptByMarks): a grid
// takes its last decision only while its own marks and its interface neighbours' are those it was made
// from. Two boxes joined by an interface, a hole in the right one next to the interface: moving the hole
// changes the left box's never-solving cells and receivers although its own marks did not change.
#include <gtest/gtest.h>

#include "assembly_cases.hpp"
#include "overset/fringe_marking.hpp"

namespace freeflight::overset {
namespace {

using testing::box_grid;

struct TwoBoxes {
  std::vector<OversetGrid> grids;
  std::vector<grid::BlockInterface> faces;
};

TwoBoxes two_boxes() {
  TwoBoxes t;
  t.grids.push_back(box_grid({0, 0, 0}, {1, 1, 1}, {6, 6, 6}, 0, -1, "left"));
  t.grids.push_back(box_grid({1, 0, 0}, {2, 1, 1}, {6, 6, 6}, 0, -1, "right"));
  const std::vector<grid::StructuredBlock> blocks{t.grids[0].block0, t.grids[1].block0};
  t.faces = grid::find_interfaces(blocks, nullptr, 1e-6);
  return t;
}

// The cut's marks: every cell a field cell, the right box's `hole` a hole.
std::vector<GhostedArray<int>> cut_with_hole(const TwoBoxes& t, const Cell& hole) {
  std::vector<GhostedArray<int>> marks;
  for (const OversetGrid& g : t.grids) marks.emplace_back(g.cells(), grid::block_ghosts, 1, mark_field);
  marks[1](hole[0], hole[1], hole[2]) = mark_hole;
  return marks;
}

TEST(KeptByMarks, AGridIsDecidedAgainWhenItsInterfaceNeighbourChanges) {
  const TwoBoxes t = two_boxes();
  ASSERT_EQ(t.faces.size(), 2u);
  const CellNeighbours nb(t.grids, t.faces);
  EXPECT_EQ(nb.linked_grids(0), std::vector<int>{1});
  EXPECT_EQ(nb.linked_grids(1), std::vector<int>{0});
  KeptByMarks never_solving, fringes;
  // The hole at the interface, moved along it, then back, then twice the same.
  for (const Cell& hole : {Cell{0, 3, 3}, Cell{0, 1, 1}, Cell{0, 3, 3}, Cell{0, 3, 3}}) {
    std::vector<GhostedArray<int>> kept = cut_with_hole(t, hole), fresh = kept;
    mark_never_solving(t.grids, nb, 2, kept, &never_solving);
    mark_never_solving(t.grids, nb, 2, fresh);
    for (std::size_t g = 0; g < 2; ++g) ASSERT_TRUE(kept[g].storage() == fresh[g].storage()) << g;
    // The left box's cells across the interface from the hole never solve.
    EXPECT_EQ(kept[0](5, hole[1], hole[2]), mark_forced);
    EXPECT_EQ(kept[0](4, hole[1], hole[2]), mark_forced);
    EXPECT_EQ(kept[0](3, hole[1], hole[2]), mark_field);
    const std::vector<GhostedArray<int>> ib_kept = fringe_iblank(t.grids, nb, 2, kept, &fringes),
                                         ib_fresh = fringe_iblank(t.grids, nb, 2, fresh);
    for (std::size_t g = 0; g < 2; ++g) ASSERT_TRUE(ib_kept[g].storage() == ib_fresh[g].storage()) << g;
    EXPECT_EQ(ib_kept[0](5, hole[1], hole[2]), grid::iblank_fringe);
  }
}

}  // namespace
}  // namespace freeflight::overset
