// Overset assembly without bodies: a finer box inside a coarse background (aligned, rotated, with a
// priority override, sticking out of the background) and a background of two blocks.
#include <gtest/gtest.h>

#include <cmath>

#include "assembly_cases.hpp"
#include "core/quat.hpp"

using namespace freeflight;
using namespace freeflight::overset;
using namespace freeflight::overset::testing;

namespace {

// Background [-2.5, 2.5]^3, h = 0.25; inner [-1.6, 1.6]^3, h = 0.1.
std::vector<OversetGrid> box_in_box() {
  std::vector<OversetGrid> g;
  g.push_back(box_grid({-2.5, -2.5, -2.5}, {2.5, 2.5, 2.5}, {20, 20, 20}, 0, -1, "background"));
  g.push_back(inner_box({-1.6, -1.6, -1.6}, {1.6, 1.6, 1.6}, {32, 32, 32}, 1, "inner"));
  return g;
}

// The number of the cell's indices that lie in [lo, hi] (for box patterns).
int dims_in(const std::array<int, 3>& c, int lo, int hi) {
  int n = 0;
  for (int d = 0; d < 3; ++d) n += c[std::size_t(d)] >= lo && c[std::size_t(d)] <= hi;
  return n;
}

// Every receiver has a donor whose weights reproduce its position (a linear field) in C. Newton's
// tolerance (1e-13 in local coordinates) times the cell size bounds the error far below 1e-10.
void expect_exact_weights(const Assembler& a, const Assembly& r, std::span<const RigidTransform> poses) {
  for (const Receiver& rc : r.receivers) {
    if (rc.orphan) continue;
    const Vec3 p = interpolated_position(a, poses, rc.donor);
    ASSERT_NEAR(p.x, rc.position.x, 1e-10);
    ASSERT_NEAR(p.y, rc.position.y, 1e-10);
    ASSERT_NEAR(p.z, rc.position.z, 1e-10);
    double sum = 0;
    for (double w : rc.donor.weights) sum += w;
    ASSERT_NEAR(sum, 1.0, 1e-12);
    expect_field_members(a, r, rc.donor);
  }
}

}  // namespace

TEST(Assembly, FinerInnerBoxSolvesAndTheBackgroundReceivesTwoDeepAroundIt) {
  Assembler a(box_in_box(), {}, {}, {});
  const std::vector<RigidTransform> poses(2);
  const Assembly& r = a.assemble(poses);
  ASSERT_EQ(r.iblank.size(), 2u);
  // Inner: solves except the two outer layers; of those, the cells that a solving cell reaches along one
  // index direction receive, the edges and corners (reached by none) are holes.
  for_each_index(IndexBox{{0, 0, 0}, {32, 32, 32}}, [&](int i, int j, int k) {
    const int outer = 3 - dims_in({i, j, k}, 2, 29);
    const int expected = outer == 0   ? grid::iblank_active
                         : outer == 1 ? grid::iblank_fringe
                                      : grid::iblank_hole;
    ASSERT_EQ(r.iblank[1](i, j, k), expected) << i << " " << j << " " << k;
  });
  // Background: cells whose centres (-2.375 + 0.25 i) lie in the inner grid's deep field (|x| <= 1.15:
  // stencils of cells 4 and more away from its outer boundary) do not solve: indices 5..14; of them the
  // two layers next to the solving background receive, the rest (7..12) are holes.
  for_each_index(IndexBox{{0, 0, 0}, {20, 20, 20}}, [&](int i, int j, int k) {
    const int expected = dims_in({i, j, k}, 5, 14) < 3   ? grid::iblank_active
                         : dims_in({i, j, k}, 7, 12) < 3 ? grid::iblank_fringe
                                                         : grid::iblank_hole;
    ASSERT_EQ(r.iblank[0](i, j, k), expected) << i << " " << j << " " << k;
  });
  EXPECT_EQ(r.stats.orphans, 0);
  EXPECT_EQ(r.stats.stencils_with_receivers, 0);
  EXPECT_EQ(r.stats.holes, 6 * 6 * 6 + (32 * 32 * 32 - 28 * 28 * 28 - 6 * 28 * 28 * 2));
  EXPECT_EQ(r.stats.receivers, 10 * 10 * 10 - 6 * 6 * 6 + 6 * 28 * 28 * 2);
  EXPECT_TRUE(r.fresh.empty());
  for (const Receiver& rc : r.receivers) EXPECT_NE(rc.donor.grid, rc.grid);
  expect_exact_weights(a, r, poses);
  // Receivers in grid order, then k, j, i.
  for (std::size_t n = 1; n < r.receivers.size(); ++n) {
    const Receiver &p = r.receivers[n - 1], &q = r.receivers[n];
    const auto key = [](const Receiver& x) { return std::array{x.grid, x.cell[2], x.cell[1], x.cell[0]}; };
    ASSERT_LT(key(p), key(q));
  }
  print_times("box in box", a);
}

TEST(Assembly, RotatedAndTranslatedInnerBoxHasCleanDonorsAndNoOrphans) {
  Assembler a(box_in_box(), {}, {}, {});
  std::vector<RigidTransform> poses(2);
  const double angle = 30.0 * M_PI / 180.0;
  poses[1] = RigidTransform::from(Quat::from_axis_angle({0, 0, 1}, angle), {0.1, 0.2, 0.05});
  const Assembly& r = a.assemble(poses);
  // The inner grid is finer everywhere: its pattern does not depend on the pose.
  for_each_index(IndexBox{{0, 0, 0}, {32, 32, 32}}, [&](int i, int j, int k) {
    const int outer = 3 - dims_in({i, j, k}, 2, 29);
    const int expected = outer == 0   ? grid::iblank_active
                         : outer == 1 ? grid::iblank_fringe
                                      : grid::iblank_hole;
    ASSERT_EQ(r.iblank[1](i, j, k), expected) << i << " " << j << " " << k;
  });
  EXPECT_GT(count(r.iblank[0], {20, 20, 20}, grid::iblank_hole), 0);
  EXPECT_GT(count(r.iblank[0], {20, 20, 20}, grid::iblank_fringe), 0);
  EXPECT_EQ(r.stats.orphans, 0);
  EXPECT_EQ(r.stats.stencils_with_receivers, 0);
  expect_exact_weights(a, r, poses);
  // A second assembly at the same pose (donor hints from the first) gives the same donors.
  const std::vector<Receiver> first = r.receivers;
  const Assembly& r2 = a.assemble(poses);
  ASSERT_EQ(r2.receivers.size(), first.size());
  for (std::size_t n = 0; n < first.size(); ++n) {
    EXPECT_EQ(r2.receivers[n].donor.grid, first[n].donor.grid);
    EXPECT_EQ(r2.receivers[n].donor.base, first[n].donor.base);
  }
  EXPECT_TRUE(r2.fresh.empty());
  print_times("rotated box in box (2 calls)", a);
}

// The inner box moves 0.3 in x per call: the background cells it leaves become fresh (holes under its
// deep field, now field or receivers). Their time levels were in the inner box where it stood then: the
// stencil of Q^n at the previous call's poses, of Q^{n-1} at the poses before, each reproducing the cell's
// centre there (a stencil at today's poses would be 0.3 and 0.6 off).
TEST(Assembly, FreshCellsTakeTheirLevelsWhereTheGridsStoodThen) {
  Assembler a(box_in_box(), {}, {}, {});
  std::vector<std::vector<RigidTransform>> poses(3, std::vector<RigidTransform>(2));
  for (std::size_t n = 0; n < 3; ++n) poses[n][1] = RigidTransform::translation({0.3 * double(n), 0.0, 0.0});
  a.assemble(poses[0]);
  a.assemble(poses[1]);
  const Assembly& r = a.assemble(poses[2]);
  ASSERT_FALSE(r.fresh.empty());
  int with_history = 0;
  for (const FreshCell& f : r.fresh) {
    if (!f.has_donor || f.donor.grid != 1) continue;
    ASSERT_EQ(f.grid, 0);  // the background, fixed: its centres are where they are
    const Vec3 x = a.grids()[0].metrics0.centroid(f.cell[0], f.cell[1], f.cell[2]);
    EXPECT_NEAR(norm(interpolated_position(a, poses[2], f.donor) - x), 0.0, 1e-10);
    EXPECT_NEAR(norm(interpolated_position(a, poses[1], f.level[0]) - x), 0.0, 1e-10);
    EXPECT_NEAR(norm(interpolated_position(a, poses[0], f.level[1]) - x), 0.0, 1e-10);
    ++with_history;
  }
  EXPECT_GT(with_history, 0);
}

TEST(Assembly, PriorityMakesTheCoarseBackgroundWin) {
  auto grids = box_in_box();
  grids[0].priority = 1;
  Assembler a(std::move(grids), {}, {}, {});
  const std::vector<RigidTransform> poses(2);
  const Assembly& r = a.assemble(poses);
  // Every inner cell lies in the background's field: the whole inner grid is blanked, the background
  // solves everywhere.
  EXPECT_EQ(count(r.iblank[0], {20, 20, 20}, grid::iblank_active), 20 * 20 * 20);
  EXPECT_EQ(count(r.iblank[1], {32, 32, 32}, grid::iblank_hole), 32 * 32 * 32);
  EXPECT_EQ(r.stats.receivers, 0);
}

// A store's grids interpolate among themselves before they take a background's stencil, even where the
// background's is as good: the inner box A's receivers on its +x side lie in the field of box B (cells
// as large as the background's), and take B's stencils when B is in A's body or A's group; with B in
// another body and group they take the background's (the first grid of an equal choice).
TEST(Assembly, ReceiversTakeTheirOwnAssemblysDonorsBeforeTheBackgrounds) {
  const auto donors_in_b = [](int body_b, int group_a, int group_b) {
    std::vector<OversetGrid> g;
    g.push_back(box_grid({-2.5, -2.5, -2.5}, {2.5, 2.5, 2.5}, {20, 20, 20}, 0, -1, "background"));
    g.push_back(inner_box({-1.6, -1.6, -1.6}, {1.6, 1.6, 1.6}, {32, 32, 32}, 1, "A"));
    g.push_back(inner_box({0.6, -1.75, -1.75}, {2.35, 1.75, 1.75}, {7, 14, 14}, 2, "B"));
    g[2].body = body_b;
    g[1].group = group_a;
    g[2].group = group_b;
    Assembler a(std::move(g), {}, {}, {});
    const std::vector<RigidTransform> poses(3);
    const Assembly& r = a.assemble(poses);
    int from_b = 0, from_background = 0;
    for (const Receiver& rc : r.receivers) {
      if (rc.grid != 1 || rc.orphan || !(rc.position.x > 1.35)) continue;
      (rc.donor.grid == 2 ? from_b : from_background) += rc.donor.grid == 0 || rc.donor.grid == 2 ? 1 : 0;
    }
    return std::pair{from_b, from_background};
  };
  const auto [own_b, own_bg] = donors_in_b(1, -1, -1);  // B in A's body
  EXPECT_GT(own_b, 1000);
  EXPECT_EQ(own_bg, 0);
  const auto [other_b, other_bg] = donors_in_b(2, -1, -1);  // B another body: the finer background's
  EXPECT_EQ(other_b, 0);
  EXPECT_EQ(other_bg, own_b);
  const auto [group_b, group_bg] = donors_in_b(2, 0, 0);  // another body in A's group
  EXPECT_EQ(group_b, own_b);
  EXPECT_EQ(group_bg, 0);
}

TEST(Assembly, InnerBoxOutsideTheBackgroundReportsOrphansWithPositions) {
  std::vector<OversetGrid> g;
  g.push_back(box_grid({-2, -2, -2}, {2, 2, 2}, {16, 16, 16}, 0, -1, "background"));
  g.push_back(inner_box({1.0, -0.6, -0.6}, {2.6, 0.6, 0.6}, {16, 12, 12}, 1, "sticking out"));
  Assembler a(std::move(g), {}, {}, {});
  const std::vector<RigidTransform> poses(2);
  const Assembly& r = a.assemble(poses);
  EXPECT_GT(r.stats.orphans, 0);
  std::int64_t orphans = 0;
  for (const Receiver& rc : r.receivers) {
    if (!rc.orphan) continue;
    ++orphans;
    EXPECT_EQ(rc.grid, 1);
    // Orphans are exactly the receivers outside the background (x > 2); their position is the centre.
    EXPECT_GT(rc.position.x, 2.0);
    const Vec3 c = a.grids()[1].metrics0.centroid(rc.cell[0], rc.cell[1], rc.cell[2]);
    EXPECT_DOUBLE_EQ(rc.position.x, c.x);
    EXPECT_DOUBLE_EQ(rc.position.y, c.y);
  }
  EXPECT_EQ(orphans, r.stats.orphans);
  for (const Receiver& rc : r.receivers)
    if (rc.grid == 1 && rc.position.x < 2.0) {
      EXPECT_FALSE(rc.orphan) << rc.cell[0];
    }
}

TEST(Assembly, DonorsAcrossABlockInterfaceMatchOneBackgroundBlock) {
  // The same background as one block and as two blocks joined at x = 0: the same iblank and the same
  // interpolated values, with stencils that reach over the interface.
  const auto inner = [] {
    return inner_box({-0.75, -0.8, -0.8}, {0.85, 0.8, 0.8}, {16, 16, 16}, 1, "inner");
  };
  std::vector<OversetGrid> one;
  one.push_back(box_grid({-2, -2, -2}, {2, 2, 2}, {16, 16, 16}, 0, -1, "background"));
  one.push_back(inner());
  std::vector<OversetGrid> two;
  two.push_back(box_grid({-2, -2, -2}, {0, 2, 2}, {8, 16, 16}, 0, -1, "left"));
  two.push_back(box_grid({0, -2, -2}, {2, 2, 2}, {8, 16, 16}, 0, -1, "right"));
  two.push_back(inner());
  const std::vector<grid::StructuredBlock> blocks{two[0].block0, two[1].block0};
  std::vector<grid::BlockInterface> faces = grid::find_interfaces(blocks, nullptr, 1e-6);
  ASSERT_EQ(faces.size(), 2u);
  Assembler a1(std::move(one), {}, {}, {});
  Assembler a2(std::move(two), faces, {}, {});
  const std::vector<RigidTransform> p1(2), p2(3);
  const Assembly& r1 = a1.assemble(p1);
  const Assembly& r2 = a2.assemble(p2);
  for_each_index(IndexBox{{-2, 0, 0}, {18, 16, 16}}, [&](int i, int j, int k) {
    const int v1 = r1.iblank[0](i, j, k);
    const int v2 = i < 8 ? r2.iblank[0](i, j, k) : r2.iblank[1](i - 8, j, k);
    if (i >= 0 && i < 16) {
      ASSERT_EQ(v1, v2) << i << " " << j << " " << k;
    }
    // Ghosts over the interface carry the neighbour's value.
    if (i >= 8 && i < 10) {
      ASSERT_EQ(r2.iblank[0](i, j, k), r2.iblank[1](i - 8, j, k));
    }
    if (i >= 6 && i < 8) {
      ASSERT_EQ(r2.iblank[1](i - 8, j, k), r2.iblank[0](i, j, k));
    }
  });
  EXPECT_GT(count(r1.iblank[0], {16, 16, 16}, grid::iblank_fringe), 0);
  ASSERT_EQ(r1.stats.receivers, r2.stats.receivers);
  EXPECT_EQ(r2.stats.orphans, 0);
  EXPECT_EQ(r1.stats.stencils_with_receivers, r2.stats.stencils_with_receivers);
  int across = 0;
  for (const Receiver& rc : r2.receivers) {
    if (rc.orphan) continue;
    const Vec3 p = interpolated_position(a2, p2, rc.donor);
    ASSERT_NEAR(p.x, rc.position.x, 1e-10);
    ASSERT_NEAR(p.y, rc.position.y, 1e-10);
    ASSERT_NEAR(p.z, rc.position.z, 1e-10);
    across += (rc.donor.grid == 0 && rc.donor.base[0] == 7) || (rc.donor.grid == 1 && rc.donor.base[0] == -1);
  }
  EXPECT_GT(across, 0);
  print_times("two-block background", a2);
}
