#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "grid/generators.hpp"
#include "grid/metrics.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

double total_volume(const BlockMetrics& m) {
  double v = 0.0;
  for_each_index(IndexBox{{0, 0, 0}, m.cells}, [&](int i, int j, int k) { v += m.volume(i, j, k); });
  return v;
}
}  // namespace

TEST(Distribution, UniformAndClustered) {
  const auto u = distribution(4, {});
  EXPECT_EQ(u, (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  for (ClusterEnd end : {ClusterEnd::low, ClusterEnd::high, ClusterEnd::both}) {
    const auto s = distribution(20, {end, 0.005});
    ASSERT_EQ(s.size(), 21u);
    EXPECT_EQ(s.front(), 0.0);
    EXPECT_EQ(s.back(), 1.0);
    for (int m = 0; m < 20; ++m) EXPECT_GT(s[m + 1], s[m]);
    // 200 bisection steps in log(delta) pin the spacing far below 1e-12.
    if (end != ClusterEnd::high) {
      EXPECT_NEAR(s[1] - s[0], 0.005, 1e-12);
    }
    if (end != ClusterEnd::low) {
      EXPECT_NEAR(s[20] - s[19], 0.005, 1e-12);
    }
    if (end == ClusterEnd::low) {
      EXPECT_GT(s[20] - s[19], 0.05);
    }  // it really stretches
  }
  EXPECT_THROW(distribution(10, {ClusterEnd::low, 0.2}), InputError);  // wider than uniform
  EXPECT_THROW(distribution(10, {ClusterEnd::low, 0.0}), InputError);
}

TEST(Generators, BoxVolumeAndClustering) {
  BoxParams p;
  p.lo = {-1, 0, 2};
  p.hi = {3, 0.5, 2.25};
  p.cells = {8, 10, 3};
  p.clustering[1] = {ClusterEnd::low, 0.01};
  const auto b = make_box(p);
  const auto m = checked_metrics(b);
  // Sum of 240 positive volumes of an axis-aligned box: round-off ~1e-15 relative.
  EXPECT_NEAR(total_volume(m), 4 * 0.5 * 0.25, 1e-14);
  EXPECT_NEAR(b.vertex(0, 1, 0).y - b.vertex(0, 0, 0).y, 0.01 * 0.5, 1e-13);
  EXPECT_EQ(b.vertex(8, 10, 3).x, 3.0);
  EXPECT_EQ(b.name(), "box");
  EXPECT_THROW(make_box(BoxParams{.lo = {0, 0, 0}, .hi = {1, -1, 1}}), InputError);
}

TEST(Generators, RampOfThesisTable3) {
  const RampParams p;  // defaults: 15 deg, 199 x 50 x 11, 0.5 ahead of the corner, ramp 1.5 along x
  const auto b = make_ramp(p);
  EXPECT_EQ(b.cells(), (std::array<int, 3>{199, 50, 11}));
  const auto m = checked_metrics(b);
  const double area = (p.upstream_length + p.ramp_length) * p.height -
                      0.5 * p.ramp_length * p.ramp_length * std::tan(p.angle);
  // Cells are extruded trapezoids (planar faces): exact volumes; 1e5 additions of O(1e-6) values.
  EXPECT_NEAR(total_volume(m), area * p.span, 1e-12);
  // Corner at i = 50 (199 * 0.5 / 2.0 = 49.75, rounded), exactly at x = 0.
  EXPECT_EQ(b.vertex(50, 0, 0).x, 0.0);
  EXPECT_LT(b.vertex(49, 0, 0).x, 0.0);
  for (int i = 50; i <= 199; ++i) {
    const Vec3 w = b.vertex(i, 0, 5);
    EXPECT_NEAR(w.y, w.x * std::tan(15 * deg), 1e-15);
    EXPECT_EQ(b.vertex(i, 50, 5).y, 1.0);
  }
  EXPECT_EQ(b.vertex(199, 0, 0).x, 1.5);
  EXPECT_NEAR(b.vertex(3, 0, 11).z, 0.1, 1e-16);
  // The wall face normal (j-face, toward +j) on the ramp is (-sin, cos, 0).
  const Vec3 n = normalized(m.area(1, 120, 0, 3));
  EXPECT_NEAR(n.x, -std::sin(15 * deg), 1e-14);
  EXPECT_NEAR(n.y, std::cos(15 * deg), 1e-14);
}

TEST(Generators, RampAnyAngleAndWallClustering) {
  for (double a : {-10.0, 5.0, 30.0}) {
    RampParams p;
    p.angle = a * deg;
    p.cells = {40, 20, 2};
    p.upstream_cells = 10;
    p.height = 2.0;
    p.wall_clustering = {ClusterEnd::low, 0.01};
    const auto b = make_ramp(p);
    const auto m = checked_metrics(b);
    const double area = 2.0 * 2.0 - 0.5 * 1.5 * 1.5 * std::tan(p.angle);
    EXPECT_NEAR(total_volume(m), area * p.span, 1e-13);
    EXPECT_EQ(b.vertex(10, 0, 0).x, 0.0);
    // First cell at the end of the ramp: 1 % of the local column height.
    const double column = 2.0 - 1.5 * std::tan(p.angle);
    EXPECT_NEAR(b.vertex(40, 1, 0).y - b.vertex(40, 0, 0).y, 0.01 * column, 1e-12);
  }
  RampParams steep;
  steep.angle = 40 * deg;  // 1.5 tan 40 = 1.26 > height 1
  EXPECT_THROW(make_ramp(steep), InputError);
  RampParams bad;
  bad.angle = 85 * deg;
  EXPECT_THROW(make_ramp(bad), InputError);
}

TEST(Generators, WavyBoxIsValidStretchedAndNonOrthogonal) {
  WavyBoxParams p;
  p.cells = {10, 12, 8};
  const auto b = make_wavy_box(p);
  const auto m = checked_metrics(b);
  double min_v = 1e300, max_v = 0, max_angle = 0;
  for_each_index(b.cell_box(), [&](int i, int j, int k) {
    min_v = std::min(min_v, m.volume(i, j, k));
    max_v = std::max(max_v, m.volume(i, j, k));
    const Vec3 ni = normalized(m.area(0, i, j, k)), nj = normalized(m.area(1, i, j, k));
    max_angle = std::max(max_angle, std::abs(std::asin(std::min(1.0, std::abs(dot(ni, nj))))));
  });
  EXPECT_GT(min_v, 0.0);
  EXPECT_GT(max_v / min_v, 3.0);   // stretched: e^1 per direction at the far corner
  EXPECT_GT(max_angle, 10 * deg);  // non-orthogonal
  // Faces are non-planar: the two triangles of some face have different normals.
  bool nonplanar = false;
  for_each_index(b.cell_box(), [&](int i, int j, int k) {
    const Vec3 a = b.vertex(i, j, k), bb = b.vertex(i, j + 1, k), c = b.vertex(i, j + 1, k + 1),
               d = b.vertex(i, j, k + 1);
    const Vec3 n1 = normalized(cross(bb - a, c - a)), n2 = normalized(cross(c - a, d - a));
    if (norm(n1 - n2) > 1e-3) nonplanar = true;
  });
  EXPECT_TRUE(nonplanar);
}
