#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "grid/generators.hpp"
#include "grid/interface_detection.hpp"
#include "grid/metrics.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {

constexpr double pi = std::numbers::pi;

double total_volume(const BlockMetrics& m) {
  double v = 0.0;
  for_each_index(IndexBox{{0, 0, 0}, m.cells}, [&](int i, int j, int k) { v += m.volume(i, j, k); });
  return v;
}

// The largest |sum of outward face area vectors| of any interior cell, relative to its largest face.
double worst_closure(const BlockMetrics& m) {
  double worst = 0.0;
  for_each_index(IndexBox{{0, 0, 0}, m.cells}, [&](int i, int j, int k) {
    Vec3 sum{};
    double largest = 0.0;
    for (int d = 0; d < 3; ++d) {
      const std::array<int, 3> e{d == 0, d == 1, d == 2};
      const Vec3 lo = m.area(d, i, j, k), hi = m.area(d, i + e[0], j + e[1], k + e[2]);
      sum += hi - lo;
      largest = std::max({largest, norm(lo), norm(hi)});
    }
    worst = std::max(worst, norm(sum) / largest);
  });
  return worst;
}

std::vector<StructuredBlock> cylinder(std::array<int, 3> cells, int blocks, double wall_spacing = 0.0) {
  std::vector<StructuredBlock> out;
  for (int b = 0; b < blocks; ++b) {
    CylinderOGridParams p;
    p.cells = cells;
    p.blocks = blocks;
    p.block = b;
    p.index = b;
    p.wall_spacing = wall_spacing;
    out.push_back(make_cylinder_block(p));
  }
  return out;
}

}  // namespace

TEST(CylinderOGrid, VolumeIsTheInscribedPolygonAnnulusAndConvergesAtSecondOrder) {
  const CylinderOGridParams p;  // radius 0.5, outer 10, span 0.1
  const double exact = pi * (p.outer_radius * p.outer_radius - p.radius * p.radius) * p.span;
  double previous_error = 0.0;
  for (int n : {16, 32, 64}) {
    double v = 0.0;
    for (const auto& b : cylinder({n, 8, 2}, 4, 0.02)) v += total_volume(checked_metrics(b));
    // Straight-sided cells with planar faces: the grid is exactly the annulus between two inscribed
    // n-gons, (n / 2) sin(2 pi / n) (R^2 - r^2) span; the sum of 512..2048 volumes is exact to ~1e-14.
    const double polygon =
        0.5 * n * std::sin(2 * pi / n) * (p.outer_radius * p.outer_radius - p.radius * p.radius) * p.span;
    EXPECT_NEAR(v, polygon, 1e-13 * polygon);
    const double error = exact - v;
    EXPECT_GT(error, 0.0);
    if (previous_error > 0.0) {
      EXPECT_NEAR(previous_error / error, 4.0, 0.05);  // (2 pi / n)^2 / 6 relative
    }
    previous_error = error;
  }
}

TEST(CylinderOGrid, LayoutSpacingAndClosedCells) {
  const auto blocks = cylinder({16, 8, 2}, 4, 0.02);
  for (int b = 0; b < 4; ++b) {
    const auto& g = blocks[std::size_t(b)];
    EXPECT_EQ(g.cells(), (std::array<int, 3>{4, 8, 2}));
    // Block b starts at theta = -pi b / 2 on the wall (r = 0.5) and runs clockwise.
    const Vec3 start = g.vertex(0, 0, 0);
    EXPECT_NEAR(start.x, 0.5 * std::cos(-pi * b / 2), 1e-15);
    EXPECT_NEAR(start.y, 0.5 * std::sin(-pi * b / 2), 1e-15);
    EXPECT_LT(norm(g.vertex(1, 0, 0) -
                   Vec3{0.5 * std::cos(-pi * (4 * b + 1) / 8), 0.5 * std::sin(-pi * (4 * b + 1) / 8), 0.0}),
              1e-15);
    // Geometric stretching from the wall: the first spacing is 2 % of the radial extent, the far field at
    // r = 10 exactly.
    EXPECT_NEAR(norm(g.vertex(0, 1, 0)) - 0.5, 0.02 * 9.5, 1e-12);
    EXPECT_NEAR(std::hypot(g.vertex(2, 8, 1).x, g.vertex(2, 8, 1).y), 10.0, 1e-14);
    EXPECT_EQ(g.vertex(3, 5, 2).z, 0.1);
    const BlockMetrics m = checked_metrics(g);
    EXPECT_LT(worst_closure(m), 1e-14);  // round-off of a sum of six area vectors
  }
  // Neighbours share their seam vertices bit for bit (the last block's end is the first's start).
  for (int b = 0; b < 4; ++b) {
    const auto& a = blocks[std::size_t(b)];
    const auto& c = blocks[std::size_t((b + 1) % 4)];
    for (int j = 0; j <= 8; ++j) {
      EXPECT_EQ(a.vertex(4, j, 1).x, c.vertex(0, j, 1).x);
      EXPECT_EQ(a.vertex(4, j, 1).y, c.vertex(0, j, 1).y);
    }
  }
}

TEST(CylinderOGrid, InterfacesOfFourBlocksAndOfTheOneBlockSeam) {
  const auto four = cylinder({16, 4, 1}, 4);
  const auto found = find_interfaces(four, nullptr, 1e-6);
  ASSERT_EQ(found.size(), 8u);  // four interfaces, two entries each
  for (int b = 0; b < 4; ++b) {
    const BlockInterface& lo = found[std::size_t(2 * b)];
    const BlockInterface& hi = found[std::size_t(2 * b + 1)];
    EXPECT_EQ(lo.block, b);
    EXPECT_EQ(lo.side, Side::imin);
    EXPECT_EQ(lo.donor, (b + 3) % 4);
    EXPECT_EQ(lo.cells, (IndexBox{{0, 0, 0}, {1, 4, 1}}));
    EXPECT_EQ(lo.to_donor, (IndexTransform{{0, 1, 2}, {1, 1, 1}, {4, 0, 0}}));
    EXPECT_EQ(hi.side, Side::imax);
    EXPECT_EQ(hi.donor, (b + 1) % 4);
    EXPECT_EQ(hi.to_donor, (IndexTransform{{0, 1, 2}, {1, 1, 1}, {-4, 0, 0}}));
  }
  const auto one = cylinder({12, 4, 1}, 1);
  const auto seam = find_interfaces(one, nullptr, 1e-6);
  ASSERT_EQ(seam.size(), 2u);
  EXPECT_EQ(seam[0].side, Side::imin);
  EXPECT_EQ(seam[0].donor, 0);
  EXPECT_EQ(seam[0].to_donor.offset, (std::array<int, 3>{12, 0, 0}));
  EXPECT_EQ(seam[1].side, Side::imax);
  EXPECT_EQ(seam[1].cells, (IndexBox{{11, 0, 0}, {12, 4, 1}}));
}

TEST(CylinderOGrid, RefusesBadParameters) {
  CylinderOGridParams p;
  p.cells = {18, 4, 1};
  EXPECT_THROW(make_cylinder_block(p), InputError);  // 18 around in 4 blocks
  p.cells = {16, 4, 1};
  p.block = 4;
  EXPECT_THROW(make_cylinder_block(p), InputError);
  p.block = 0;
  p.outer_radius = 0.4;
  EXPECT_THROW(make_cylinder_block(p), InputError);
  p.outer_radius = 10;
  p.wall_spacing = 0.5;  // wider than uniform
  EXPECT_THROW(make_cylinder_block(p), InputError);
  p.wall_spacing = 0;
  p.blocks = 1;
  p.cells = {2, 4, 1};
  EXPECT_THROW(make_cylinder_block(p), InputError);
}

TEST(Sphere, ValidWithItsPolarAxesClosedCellsAndSecondOrderVolume) {
  SphereParams p;  // radius 0.5, outer 5
  const double exact = 4.0 / 3.0 * pi * (std::pow(p.outer_radius, 3) - std::pow(p.radius, 3));
  double previous_error = 0.0;
  for (int n : {8, 16, 32}) {
    p.cells = {4, n, 2 * n};
    const StructuredBlock s = make_sphere(p);  // validate_geometry accepts the prisms next to the axes
    const BlockMetrics m = checked_metrics(s);
    EXPECT_LT(worst_closure(m), 1e-14);
    // The polar faces have zero area exactly, and their cells a positive volume.
    for (int k = 0; k < 2 * n; ++k)
      for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(norm(m.area(1, i, 0, k)), 0.0);
        EXPECT_EQ(norm(m.area(1, i, n, k)), 0.0);
        EXPECT_GT(m.volume(i, 0, k), 0.0);
        EXPECT_GT(m.volume(i, n - 1, k), 0.0);
      }
    const double error = exact - total_volume(m);
    EXPECT_GT(error, 0.0);  // inscribed polyhedra
    if (previous_error > 0.0) {
      EXPECT_NEAR(std::log2(previous_error / error), 2.0, 0.1);
    }
    previous_error = error;
  }
}

TEST(Sphere, OnlyTheAzimuthalSeamIsAnInterface) {
  SphereParams p;
  p.cells = {3, 6, 8};
  const std::vector<StructuredBlock> s{make_sphere(p)};
  EXPECT_EQ(s[0].vertex(1, 0, 3).x, 0.0);  // on the axis
  EXPECT_EQ(s[0].vertex(1, 6, 5).y, 0.0);
  const auto found = find_interfaces(s, nullptr, 1e-6);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].side, Side::kmin);
  EXPECT_EQ(found[0].cells, (IndexBox{{0, 0, 0}, {3, 6, 1}}));
  EXPECT_EQ(found[0].to_donor, (IndexTransform{{0, 1, 2}, {1, 1, 1}, {0, 0, 8}}));
  EXPECT_EQ(found[1].side, Side::kmax);
  p.radius = 0;
  EXPECT_THROW(make_sphere(p), InputError);
}

TEST(Sphere, AxisPointsThatDifferByRoundOffStillValidateAndJoin) {
  // A grid read from a file need not repeat an axis point bit for bit: move every axis vertex by ~1e-16
  // of the radius, different for each azimuth. The prisms next to the axis then have a corner triple
  // product of ~1e-17 instead of 0, far inside validate_geometry's 1e-12 h^3, and the seam's axis
  // vertices (edges along k of ~1e-16) must still get a tolerance from the real cell sizes.
  SphereParams p;
  p.cells = {3, 6, 8};
  StructuredBlock s = make_sphere(p);
  for (int k = 0; k <= 8; ++k)
    for (int i = 0; i <= 3; ++i)
      for (int j : {0, 6}) {
        Vec3 x = s.vertex(i, j, k);
        x.x += 1e-16 * std::sin(1.0 + k + 3 * i);
        x.y += 1e-16 * std::cos(2.0 + k * i);
        s.set_vertex(i, j, k, x);
      }
  extrapolate_ghost_vertices(s);
  EXPECT_NO_THROW(checked_metrics(s));
  const std::vector<StructuredBlock> blocks{s};
  const auto found = find_interfaces(blocks, nullptr, 1e-6);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].cells, (IndexBox{{0, 0, 0}, {3, 6, 1}}));
}
