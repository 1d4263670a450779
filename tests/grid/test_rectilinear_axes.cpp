// Point location along coordinate lines (grid/rectilinear_axes.hpp): found on a Cartesian box and a
// stretched background, refused on a curved or turned block; its cells and stencils are those of the
// general walks and Newton inversions of grid/cell_locator.hpp to round-off, linear fields are
// interpolated exactly, and points outside or on shared faces are answered as documented.
#include <gtest/gtest.h>

#include <random>

#include "core/quat.hpp"
#include "core/rigid_transform.hpp"
#include "grid/cartesian_grids.hpp"
#include "grid/cell_locator.hpp"
#include "grid/generators.hpp"
#include "grid/rectilinear_axes.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {

StructuredBlock stretched_box() {
  BoxParams p;
  p.lo = {-1.0, 0.5, 2.0};
  p.hi = {3.0, 2.0, 2.7};
  p.cells = {9, 7, 5};
  p.clustering[0] = {ClusterEnd::both, 0.02};
  p.clustering[2] = {ClusterEnd::low, 0.05};
  return make_box(p);
}

// The general answer: a walk from the middle, then the stencil walk from its cell.
std::optional<CellLocation> general(const StructuredBlock& b, const BlockMetrics& m, const Vec3& p) {
  const CellLocator loc(b, m);
  return loc.locate(p);
}

}  // namespace

TEST(RectilinearAxes, FoundOnBoxesAndBackgroundsRefusedOnCurvedOrTurnedBlocks) {
  const StructuredBlock box = stretched_box();
  const auto axes = rectilinear_axes(box, compute_metrics(box));
  ASSERT_TRUE(axes);
  EXPECT_EQ(axes->vertex[0].size(), 10u);
  EXPECT_EQ(axes->centroid[2].size(), 7u);  // 5 cells and a ghost layer at each end
  EXPECT_DOUBLE_EQ(axes->vertex[1].front(), 0.5);
  EXPECT_DOUBLE_EQ(axes->vertex[0].back(), 3.0);

  BackgroundParams bp;
  bp.core_lo = {-1.0, -1.0, -1.0};
  bp.core_hi = {1.0, 1.0, 1.0};
  bp.core_spacing = 0.25;
  bp.lo = {-4.0, -4.0, -4.0};
  bp.hi = {4.0, 4.0, 4.0};
  const StructuredBlock bg = make_background(bp).grid;
  EXPECT_TRUE(rectilinear_axes(bg, compute_metrics(bg)));

  WavyBoxParams wp;
  wp.cells = {6, 5, 4};
  wp.amplitude = 0.04;
  const StructuredBlock wavy = make_wavy_box(wp);
  EXPECT_FALSE(rectilinear_axes(wavy, compute_metrics(wavy)));

  StructuredBlock turned = box;
  apply_transform(turned, RigidTransform::from(Quat::from_axis_angle({0.0, 0.0, 1.0}, 0.3), {0.0, 0.0, 0.0}));
  EXPECT_FALSE(rectilinear_axes(turned, compute_metrics(turned)));
}

TEST(RectilinearAxes, CellsAndStencilsAreTheGeneralLocatorsToRoundOff) {
  const StructuredBlock b = stretched_box();
  const BlockMetrics m = compute_metrics(b);
  const auto axes = rectilinear_axes(b, m);
  ASSERT_TRUE(axes);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-1.0, 3.0), uy(0.5, 2.0), uz(2.0, 2.7);
  const Vec3 a{0.7, -1.9, 2.3};
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 p{ux(rng), uy(rng), uz(rng)};
    const auto hit = rectilinear_cell(*axes, p);
    const auto ref = general(b, m, p);
    ASSERT_TRUE(hit);
    ASSERT_TRUE(ref);
    EXPECT_EQ(hit->cell, ref->cell);
    EXPECT_NEAR(norm(hit->local - ref->local), 0.0, 1e-12);
    const InterpolationStencil s = rectilinear_stencil(*axes, p);
    EXPECT_EQ(s.base, ref->stencil.base);
    double f = 0.0, f_ref = 0.0;
    for (int n = 0; n < 8; ++n) {
      EXPECT_NEAR(s.weights[std::size_t(n)], ref->stencil.weights[std::size_t(n)], 1e-12);
      const Vec3 x = m.centroid(s.base[0] + (n & 1), s.base[1] + ((n >> 1) & 1), s.base[2] + ((n >> 2) & 1));
      f += s.weights[std::size_t(n)] * dot(a, x);
      f_ref += ref->stencil.weights[std::size_t(n)] * dot(a, x);
    }
    // A linear field at the centroids is reproduced at the point (ghost centroids extrapolate linearly).
    EXPECT_NEAR(f, dot(a, p), 1e-12);
    EXPECT_NEAR(f, f_ref, 1e-12);
  }
}

TEST(RectilinearAxes, OutsidePointsAndSharedFaces) {
  const StructuredBlock b = stretched_box();
  const auto axes = rectilinear_axes(b, compute_metrics(b));
  ASSERT_TRUE(axes);
  EXPECT_FALSE(rectilinear_cell(*axes, {3.01, 1.0, 2.3}));
  EXPECT_FALSE(rectilinear_cell(*axes, {0.0, 0.49, 2.3}));
  // The block's own corner and faces belong to it.
  const auto corner = rectilinear_cell(*axes, {3.0, 2.0, 2.7});
  ASSERT_TRUE(corner);
  EXPECT_EQ(corner->cell, (std::array<int, 3>{8, 6, 4}));
  EXPECT_DOUBLE_EQ(corner->local.x, 1.0);
  // A point on the face between cells 3 and 4 along i, or within the tolerance above it, belongs to
  // cell 3, at local 1; further above, to cell 4.
  const double x4 = axes->vertex[0][4], h = axes->vertex[0][5] - x4;
  for (const double x : {x4, x4 + 1e-12 * h}) {
    const auto on = rectilinear_cell(*axes, {x, 1.0, 2.3});
    ASSERT_TRUE(on);
    EXPECT_EQ(on->cell[0], 3);
    EXPECT_NEAR(on->local.x, 1.0, 1e-11);
  }
  const auto above = rectilinear_cell(*axes, {x4 + 1e-6 * h, 1.0, 2.3});
  ASSERT_TRUE(above);
  EXPECT_EQ(above->cell[0], 4);
  // Beyond the ghost centres the stencil extrapolates from the outermost dual cell.
  const InterpolationStencil s = rectilinear_stencil(*axes, {3.0, 2.0, 2.0});
  EXPECT_EQ(s.base[0], 8);
  EXPECT_EQ(s.base[2], -1);
}
