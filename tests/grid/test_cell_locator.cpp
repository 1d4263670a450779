#include <gtest/gtest.h>

#include <random>

#include "grid/cell_locator.hpp"
#include "grid/generators.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {

Vec3 trilinear_point(const std::array<Vec3, 8>& x, const Vec3& l) {
  const auto w = trilinear_weights(l);
  Vec3 p{};
  for (int n = 0; n < 8; ++n) p += w[n] * x[n];
  return p;
}

// f(x) = a.x + b at every cell centroid, ghosts included.
GhostedArray<double> linear_field(const BlockMetrics& m, const Vec3& a, double b) {
  GhostedArray<double> f(m.cells, block_ghosts, 1, 0.0);
  for_each_index(f.layout().with_ghosts(),
                 [&](int i, int j, int k) { f(i, j, k) = dot(a, m.centroid(i, j, k)) + b; });
  return f;
}

}  // namespace

TEST(CellLocator, NewtonInvertsTheTrilinearMap) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.25, 0.25), l(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<Vec3, 8> x;
    for (int n = 0; n < 8; ++n)
      x[n] = Vec3{double(n & 1) + u(rng), double((n >> 1) & 1) + u(rng), double((n >> 2) & 1) + u(rng)};
    const Vec3 local{l(rng), l(rng), l(rng)};
    const auto inv = invert_trilinear(x, trilinear_point(x, local));
    ASSERT_TRUE(inv.converged);
    // Newton stops at |step| < 1e-13 on an O(1) well-conditioned map.
    EXPECT_NEAR(norm(inv.local - local), 0.0, 1e-12);
  }
}

TEST(CellLocator, LinearFieldsAreInterpolatedExactlyOnACurvedGrid) {
  WavyBoxParams p;
  p.cells = {9, 7, 6};
  p.amplitude = 0.04;
  const auto b = make_wavy_box(p);
  const auto m = compute_metrics(b);
  const CellLocator loc(b, m);
  const Vec3 a{0.7, -1.9, 2.3};
  const auto f = linear_field(m, a, 0.25);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::optional<std::array<int, 3>> hint;
  int located = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // A random point inside a random cell, so it is inside the block.
    const std::array<int, 3> c{int(u(rng) * 9), int(u(rng) * 7), int(u(rng) * 6)};
    std::array<Vec3, 8> x;
    for (int n = 0; n < 8; ++n) x[n] = b.vertex(c[0] + (n & 1), c[1] + ((n >> 1) & 1), c[2] + ((n >> 2) & 1));
    const Vec3 pt = trilinear_point(x, {u(rng), u(rng), u(rng)});
    const auto r = loc.locate(pt, trial % 2 ? hint : std::nullopt);
    ASSERT_TRUE(r.has_value());
    hint = r->cell;
    ++located;
    EXPECT_EQ(r->cell, c);
    double wsum = 0.0;
    for (double w : r->stencil.weights) wsum += w;
    EXPECT_NEAR(wsum, 1.0, 1e-14);
    // Exact for linear fields up to the Newton tolerance times |a| (~3) times the grid size (~2).
    EXPECT_NEAR(interpolate(std::as_const(f).view(), r->stencil), dot(a, pt) + 0.25, 1e-11);
  }
  EXPECT_EQ(located, 300);
}

TEST(CellLocator, PointsNearTheWallUseGhostCentroids) {
  RampParams p;
  p.cells = {40, 20, 3};
  p.wall_clustering = {ClusterEnd::low, 0.005};
  const auto b = make_ramp(p);
  const auto m = compute_metrics(b);
  const CellLocator loc(b, m);
  const auto f = linear_field(m, {1.0, 2.0, -0.5}, 0.0);
  // Just above the ramp wall, below the first cell centroid: the stencil reaches the ghost cell j = -1.
  const double x = 0.75, y = x * std::tan(p.angle) + 1e-4;
  const auto r = loc.locate({x, y, 0.05});
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->cell[1], 0);
  EXPECT_EQ(r->stencil.base[1], -1);
  EXPECT_NEAR(interpolate(std::as_const(f).view(), r->stencil), x + 2 * y - 0.025, 1e-12);
  // A point on the corner line, on a shared vertex plane.
  const auto corner = loc.locate({0.0, 0.5, 0.0});
  ASSERT_TRUE(corner.has_value());
  EXPECT_NEAR(interpolate(std::as_const(f).view(), corner->stencil), 1.0, 1e-12);
}

TEST(CellLocator, PointsOutsideTheBlockAreNotFound) {
  const auto b = make_ramp(RampParams{.cells = {20, 10, 2}});
  const auto m = compute_metrics(b);
  const CellLocator loc(b, m);
  EXPECT_FALSE(loc.locate({1.0, 0.1, 0.05}).has_value());   // below the ramp surface (inside the solid)
  EXPECT_FALSE(loc.locate({-0.6, 0.5, 0.05}).has_value());  // upstream of the inlet
  EXPECT_FALSE(loc.locate({0.5, 0.5, 0.2}).has_value());    // beyond the span
  EXPECT_TRUE(
      loc.locate({1.0, 0.5, 0.05}, std::array<int, 3>{0, 0, 0}).has_value());  // a far hint still works
}

// The probes' containment rule (coupling/flow_output.hpp): a point on a block face, edge or corner is in
// the block (the cell touching it), one a hair outside is not; a point below a ramp wall (inside the
// solid) is in no cell, however close to the wall.
TEST(CellLocator, BlockFacesBelongToTheBlockAndTheSolidDoesNot) {
  const auto box = make_box(BoxParams{.lo = {-1.0, 0.0, 0.0}, .hi = {1.0, 2.0, 0.5}, .cells = {4, 5, 2}});
  const auto bm = compute_metrics(box);
  const CellLocator in_box(box, bm);
  const auto on = [&](const Vec3& p) { return in_box.locate(p); };
  ASSERT_TRUE(on({-1.0, 0.7, 0.2}).has_value());  // imin face
  EXPECT_EQ(on({-1.0, 0.7, 0.2})->cell[0], 0);
  ASSERT_TRUE(on({0.3, 2.0, 0.2}).has_value());  // jmax face
  EXPECT_EQ(on({0.3, 2.0, 0.2})->cell[1], 4);
  EXPECT_TRUE(on({1.0, 0.0, 0.5}).has_value());  // a corner of the block
  EXPECT_FALSE(on({-1.0 - 1e-6, 0.7, 0.2}).has_value());
  EXPECT_FALSE(on({0.3, 2.0 + 1e-6, 0.2}).has_value());
  EXPECT_FALSE(on({0.3, 0.7, -1e-6}).has_value());

  const auto ramp = make_ramp(RampParams{.cells = {20, 10, 2}});
  const auto rm = compute_metrics(ramp);
  const CellLocator in_ramp(ramp, rm);
  const double x = 0.8, wall = x * std::tan(RampParams{}.angle);
  EXPECT_TRUE(in_ramp.locate({x, wall, 0.05}).has_value());  // on the wall
  EXPECT_EQ(in_ramp.locate({x, wall, 0.05})->cell[1], 0);
  EXPECT_FALSE(in_ramp.locate({x, wall - 1e-6, 0.05}).has_value());  // just below it
  EXPECT_FALSE(
      in_ramp.locate({x, wall - 0.02, 0.05}).has_value());  // between the wall and the ghost centroid
}
