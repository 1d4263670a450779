#include <gtest/gtest.h>

#include <random>

#include "core/quat.hpp"
#include "grid/generators.hpp"
#include "overset/donor_locator.hpp"

using namespace freeflight;
using namespace freeflight::overset;

namespace {

OversetGrid grid_of(grid::StructuredBlock block) {
  OversetGrid g;
  g.name = block.name();
  g.block0 = std::move(block);
  g.metrics0 = grid::compute_metrics(g.block0);
  return g;
}

grid::StructuredBlock wavy(std::array<int, 3> cells, double amplitude = 0.04, double stretching = 1.0) {
  grid::WavyBoxParams p;
  p.cells = cells;
  p.amplitude = amplitude;
  p.stretching = stretching;
  return grid::make_wavy_box(p);
}

// The point at local coordinates l of cell c (the cell's trilinear map).
Vec3 point_in(const grid::StructuredBlock& b, const std::array<int, 3>& c, const Vec3& l) {
  const auto x = grid::cell_corners(b, c);
  const auto w = grid::trilinear_weights(l);
  Vec3 p{};
  for (int n = 0; n < 8; ++n) p += w[n] * x[n];
  return p;
}

Vec3 centre(const grid::BlockMetrics& m, const grid::InterpolationStencil& s, int n) {
  return m.centroid(s.base[0] + (n & 1), s.base[1] + ((n >> 1) & 1), s.base[2] + ((n >> 2) & 1));
}

// sum_n w_n x_n: the point the stencil reproduces (a linear field's value is a.(this) + b).
Vec3 stencil_point(const grid::BlockMetrics& m, const grid::InterpolationStencil& s) {
  Vec3 p{};
  for (int n = 0; n < 8; ++n) p += s.weights[n] * centre(m, s, n);
  return p;
}

struct Sampler {
  std::mt19937 rng{5};
  std::uniform_real_distribution<double> u{0.0, 1.0};
  std::array<int, 3> cell(const std::array<int, 3>& n) {
    return {int(u(rng) * n[0]) % n[0], int(u(rng) * n[1]) % n[1], int(u(rng) * n[2]) % n[2]};
  }
  // Strictly inside (away from faces, so that the containing cell is unique).
  Vec3 local() { return {0.02 + 0.96 * u(rng), 0.02 + 0.96 * u(rng), 0.02 + 0.96 * u(rng)}; }
};

}  // namespace

TEST(DonorLocator, FindsRandomPointsInACurvedGridWithAndWithoutHints) {
  const OversetGrid g = grid_of(wavy({10, 9, 8}));
  const DonorLocator loc(g);
  Sampler s;
  std::optional<std::array<int, 3>> previous;
  for (int trial = 0; trial < 400; ++trial) {
    const auto c = s.cell(g.cells());
    const Vec3 l = s.local();
    const Vec3 p = point_in(g.block0, c, l);
    const auto tree = loc.locate(p);
    ASSERT_TRUE(tree) << trial;
    EXPECT_EQ(tree->cell, c) << trial;
    // Newton stops at |step| < 1e-13 on O(1) cell maps.
    EXPECT_NEAR(norm(tree->local - l), 0.0, 1e-11);
    // A hint near the cell (walked) and the previous point's cell (anywhere: walked or tree).
    std::array<int, 3> near = c;
    for (int d = 0; d < 3; ++d) near[d] += int(s.u(s.rng) * 7) - 3;
    for (const auto& hint : {std::optional<std::array<int, 3>>(near), previous}) {
      const auto walked = loc.locate(p, hint);
      ASSERT_TRUE(walked) << trial;
      EXPECT_EQ(walked->cell, c) << trial;
      EXPECT_EQ(walked->stencil.base, tree->stencil.base) << trial;
    }
    previous = c;
  }
}

TEST(DonorLocator, PointsOutsideTheGridAreNotFound) {
  const OversetGrid g = grid_of(wavy({8, 8, 8}, 0.03, 0.0));
  const DonorLocator loc(g);
  // x = s0 + 0.2 s1, y = s1 + 0.2 s2, z = s2 + 0.2 s0 (+ waves of 0.03): (0.02, 0.02, 0.6) needs
  // s1 ~ -0.1, outside the grid yet inside its bounding box, so the Newton test (not the box) rejects it.
  const Vec3 in_box_outside{0.02, 0.02, 0.6};
  ASSERT_TRUE(loc.bounds().contains(in_box_outside));
  EXPECT_FALSE(loc.locate(in_box_outside));
  EXPECT_FALSE(loc.locate(in_box_outside, std::array<int, 3>{0, 0, 4}));
  for (const Vec3& p : {Vec3{-0.5, 0.5, 0.5}, Vec3{0.5, 2.0, 0.5}, Vec3{0.5, 0.5, 1.5}}) {
    EXPECT_FALSE(loc.locate(p));
    EXPECT_FALSE(loc.locate(p, std::array<int, 3>{4, 4, 4}));
  }
}

TEST(DonorLocator, AVertexSharedByEightCellsGoesToTheLowestFlatIndex) {
  const OversetGrid g = grid_of(wavy({6, 6, 6}));
  const DonorLocator loc(g);
  const auto hit = loc.locate(g.block0.vertex(3, 2, 4));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->cell, (std::array<int, 3>{2, 1, 3}));
  // With a hint the walk may stop in any of the eight (a tie), but in one of them.
  const auto walked = loc.locate(g.block0.vertex(3, 2, 4), std::array<int, 3>{5, 5, 5});
  ASSERT_TRUE(walked);
  for (int d = 0; d < 3; ++d) EXPECT_LE(std::abs(walked->cell[d] - hit->cell[d] - 0.5), 0.5);
}

TEST(DonorLocator, WeightsReproduceLinearFields) {
  // Affine (sheared, unstretched, no waves) and curved grids: Newton inversion of the centroids' map
  // makes sum w x_c = p to its step tolerance (1e-13) on both; 1e-12 allows the sum's round-off.
  for (const double amplitude : {0.0, 0.04}) {
    const OversetGrid g = grid_of(wavy({7, 6, 5}, amplitude, amplitude > 0 ? 1.0 : 0.0));
    const DonorLocator loc(g);
    const Vec3 a{0.7, -1.9, 2.3};
    Sampler s;
    for (int trial = 0; trial < 300; ++trial) {
      const Vec3 p = point_in(g.block0, s.cell(g.cells()), s.local());
      const auto hit = loc.locate(p);
      ASSERT_TRUE(hit);
      double sum = 0.0, f = 0.0;
      for (int n = 0; n < 8; ++n) {
        sum += hit->stencil.weights[n];
        f += hit->stencil.weights[n] * (dot(a, centre(g.metrics0, hit->stencil, n)) + 0.25);
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
      EXPECT_NEAR(norm(stencil_point(g.metrics0, hit->stencil) - p), 0.0, 1e-12) << amplitude;
      EXPECT_NEAR(f, dot(a, p) + 0.25, 1e-12);
      // Inside the dual cell: a convex combination, no extrapolation.
      for (double w : hit->stencil.weights) EXPECT_GE(w, -1e-9);
    }
  }
}

TEST(DonorLocator, PointsNearABlockFaceUseTheGhostCentres) {
  const OversetGrid g = grid_of(wavy({6, 5, 4}));
  const DonorLocator loc(g);
  const auto n = g.cells();
  // Between the boundary face and the first centroid (local < 0.5 in the boundary cell) on imin and kmax.
  const Vec3 lo = point_in(g.block0, {0, 2, 1}, {0.1, 0.6, 0.4});
  const Vec3 hi = point_in(g.block0, {3, 2, n[2] - 1}, {0.3, 0.7, 0.9});
  const auto a = loc.locate(lo), b = loc.locate(hi);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->stencil.base[0], -1);        // the ghost cell i = -1 carries weights[0, 2, 4, 6]
  EXPECT_EQ(b->stencil.base[2], n[2] - 1);  // base + 1 = n: the ghost cell k = n
  for (const auto* hit : {&*a, &*b}) {
    const Vec3 p = hit == &*a ? lo : hi;
    EXPECT_NEAR(norm(stencil_point(g.metrics0, hit->stencil) - p), 0.0, 1e-12);
    for (double w : hit->stencil.weights) EXPECT_GE(w, -1e-9);
  }
}

TEST(DonorLocator, ADonorAcrossABlockToBlockInterfaceUsesTheNeighboursCell) {
  // A = [0,1]^3 with 4^3 cells, B = [1,2] x [0,1]^2 with 8 x 4 x 4 cells: B's first cell is half as wide,
  // so A's true ghost vertices (B's) differ from the extrapolated ones.
  auto a = grid::make_box({.lo = {0, 0, 0}, .hi = {1, 1, 1}, .cells = {4, 4, 4}, .name = "A"});
  const auto b = grid::make_box({.lo = {1, 0, 0}, .hi = {2, 1, 1}, .cells = {8, 4, 4}, .name = "B"});
  const int g = grid::block_ghosts;
  for (int k = -g; k <= 4 + g; ++k)
    for (int j = -g; j <= 4 + g; ++j)
      for (int i = 1; i <= g; ++i) a.set_vertex(4 + i, j, k, b.vertex(i, j, k));
  const OversetGrid og = grid_of(std::move(a));
  const DonorLocator loc(og);
  // The last centroid of A is at x = 0.875, the ghost's (B's first cell) at 1.0625; x = 0.95 lies
  // 0.075 / 0.1875 = 0.4 of the way. In y and z halfway between centroids 0.375 and 0.625.
  const Vec3 p{0.95, 0.5, 0.5};
  const auto hit = loc.locate(p);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->cell, (std::array<int, 3>{3, 1, 1}));  // lowest flat index of the tie in y and z
  EXPECT_EQ(hit->stencil.base, (std::array<int, 3>{3, 1, 1}));
  EXPECT_NEAR(og.metrics0.centroid(4, 1, 1).x, 1.0625, 1e-14);
  // Affine dual cell: exact weights 0.6 / 0.4 in x times 0.25 in y and z (round-off of O(1) sums).
  for (int n = 0; n < 8; ++n) EXPECT_NEAR(hit->stencil.weights[n], ((n & 1) ? 0.4 : 0.6) * 0.25, 1e-13) << n;
  EXPECT_NEAR(norm(stencil_point(og.metrics0, hit->stencil) - p), 0.0, 1e-13);
}

TEST(DonorLocator, AWalkFromAFarHintFindsTheSameCell) {
  const OversetGrid g = grid_of(wavy({60, 8, 8}));
  const DonorLocator loc(g);
  Sampler s;
  for (int trial = 0; trial < 20; ++trial) {
    const std::array<int, 3> c{55 + trial % 5, trial % 8, 7 - trial % 8};
    const Vec3 p = point_in(g.block0, c, s.local());
    // 55+ cells away: more than the walk's steps, so the tree finishes; 15 away: the walk alone.
    for (const std::array<int, 3> hint : {std::array<int, 3>{0, 7, 0}, std::array<int, 3>{c[0] - 15, 0, 0}}) {
      const auto hit = loc.locate(p, hint);
      ASSERT_TRUE(hit);
      EXPECT_EQ(hit->cell, c);
    }
  }
}

TEST(DonorLocator, ARotatedGridIsQueriedInReferenceCoordinates) {
  const OversetGrid g = grid_of(wavy({8, 7, 6}));
  const DonorLocator loc(g);
  const RigidTransform pose =
      RigidTransform::from(Quat::from_axis_angle(normalized(Vec3{1, 2, -0.5}), 0.7), Vec3{3.0, -1.0, 0.5});
  auto moved = g.block0;
  grid::apply_transform(moved, pose);
  const auto moved_metrics = grid::compute_metrics(moved);
  const RigidTransform to_ref = inverse(pose);
  Sampler s;
  for (int trial = 0; trial < 100; ++trial) {
    const auto c = s.cell(g.cells());
    const Vec3 p_c = point_in(moved, c, s.local());
    const auto hit = loc.locate(to_ref.apply(p_c));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->cell, c);
    // The same weights on the moved centroids reproduce the point in frame C (rigid motion keeps the
    // trilinear maps; round-off of the O(3) coordinates and the rotation).
    EXPECT_NEAR(norm(stencil_point(moved_metrics, hit->stencil) - p_c), 0.0, 1e-11);
  }
}
