// Which superblocks cut holes: a solid's walls enclose a positive volume; walls that bound the flow (a
// ramp floor capped at its rim, a box walled all round) enclose the flow and cut nothing.
#include <gtest/gtest.h>

#include "assembly_cases.hpp"
#include "overset/hole_cut.hpp"

namespace freeflight::overset {
namespace {

using testing::overset_grid;
using testing::whole;

TEST(HoleCut, ARampFloorIsADomainNotABody) {
  grid::RampParams rp;
  rp.cells = {40, 10, 2};
  OversetGrid ramp = overset_grid(grid::make_ramp(rp), 0, -1);
  ramp.walls.push_back(whole(grid::Side::jmin, rp.cells));
  const std::vector<OversetGrid> grids{ramp};
  const std::vector<std::vector<int>> members{{0}};
  const auto bodies = superblock_bodies(grids, members, {}, AssemblyOptions{});
  // Capped at its rim, the bent floor encloses the wedge of flow above the corner: no body.
  EXPECT_FALSE(bodies[0].has_value());
}

TEST(HoleCut, ABoxWalledAllRoundEnclosesTheFlow) {
  OversetGrid box = testing::box_grid({0, 0, 0}, {1, 1, 1}, {4, 4, 4}, 0, -1, "duct");
  for (int s = 0; s < 6; ++s) box.walls.push_back(whole(grid::Side(s), {4, 4, 4}));
  const std::vector<OversetGrid> grids{box};
  const auto bodies = superblock_bodies(grids, {{0}}, {}, AssemblyOptions{});
  EXPECT_FALSE(bodies[0].has_value());
}

TEST(HoleCut, ASphereIsABody) {
  std::vector<grid::BlockInterface> interfaces;
  const std::vector<OversetGrid> grids{testing::sphere_grid(0.5, 1.5, {6, 8, 16}, 0, 0, interfaces)};
  const auto bodies = superblock_bodies(grids, {{0}}, {}, AssemblyOptions{});
  ASSERT_TRUE(bodies[0].has_value());
  EXPECT_EQ(bodies[0]->classify({0.0, 0.0, 0.0}), PointSide::inside);
  EXPECT_EQ(bodies[0]->classify({1.0, 0.0, 0.0}), PointSide::outside);
}

}  // namespace
}  // namespace freeflight::overset
