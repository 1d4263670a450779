#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "grid/cartesian_grids.hpp"
#include "grid/metrics.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {

// The vertex coordinates of a tensor-product block along direction d (the other two indices 0).
std::vector<double> line(const StructuredBlock& b, int d) {
  std::vector<double> x;
  const int n = b.cells()[d];
  for (int m = 0; m <= n; ++m) {
    std::array<int, 3> ijk{0, 0, 0};
    ijk[d] = m;
    x.push_back(b.vertex(ijk[0], ijk[1], ijk[2])[d]);
  }
  return x;
}

bool all_faces(const GeneratedBlock& g, FaceRole role) {
  return g.faces.size() == 6 &&
         std::all_of(g.faces.begin(), g.faces.end(), [&](const FaceRegion& f) { return f.role == role; });
}

}  // namespace

TEST(InterfaceMesh, UniformCubicCellsEveryFaceOverset) {
  InterfaceMeshParams p;
  p.lo = {-1.0, -0.5, -0.25};
  p.hi = {2.0, 0.5, 0.25};
  p.spacing = 0.125;
  p.name = "store.interface";
  p.index = 3;
  const GeneratedBlock g = make_interface_mesh(p);
  EXPECT_EQ(g.grid.cells(), (std::array<int, 3>{24, 8, 4}));
  EXPECT_EQ(g.grid.name(), "store.interface");
  EXPECT_EQ(g.grid.index(), 3);
  EXPECT_EQ(g.component, GridComponent::interface_mesh);
  EXPECT_TRUE(all_faces(g, FaceRole::overset));
  check_face_roles(g);
  for (int d = 0; d < 3; ++d) {
    const auto x = line(g.grid, d);
    EXPECT_EQ(x.front(), p.lo[d]);
    EXPECT_EQ(x.back(), p.hi[d]);
    // Spacing 1/8 and ends at multiples of it: every vertex is exact in binary, to round-off of one
    // multiplication and division.
    for (std::size_t m = 1; m < x.size(); ++m) EXPECT_NEAR(x[m] - x[m - 1], p.spacing, 1e-14);
  }
}

TEST(InterfaceMesh, RefusesPartCellsAndBadSpacing) {
  InterfaceMeshParams p;
  p.lo = {0.0, 0.0, 0.0};
  p.hi = {1.0, 1.0, 1.05};
  p.spacing = 0.1;
  EXPECT_THROW(make_interface_mesh(p), InputError);
  p.hi.z = 1.0;
  p.spacing = 0.0;
  EXPECT_THROW(make_interface_mesh(p), InputError);
  p.spacing = 0.1;
  p.hi.x = -1.0;
  EXPECT_THROW(make_interface_mesh(p), InputError);
}

TEST(InterfaceMesh, SizedWithFiveCellsOfTheCoarserSpacingAroundTheStore) {
  const Vec3 lo{-0.3, -2.0, -2.1}, hi{130.2, 2.0, 2.2};
  for (double background : {0.0, 0.5, 2.0}) {
    const double h = 0.7;
    const InterfaceMeshParams p = size_interface_mesh(lo, hi, h, background);
    const double margin = 5.0 * std::max(h, background);
    EXPECT_EQ(p.spacing, h);
    for (int d = 0; d < 3; ++d) {
      // The margin exactly, less round-off of the centring (lengths of order 100: 1e-12).
      EXPECT_LE(p.lo[d], lo[d] - margin + 1e-12);
      EXPECT_GE(p.hi[d], hi[d] + margin - 1e-12);
      // Rounded out to an even number of cells, by less than two.
      EXPECT_LT(p.hi[d] - p.lo[d], hi[d] - lo[d] + 2.0 * margin + 2.0 * h);
      EXPECT_EQ(std::lround((p.hi[d] - p.lo[d]) / h) % 2, 0);
      EXPECT_NEAR(0.5 * (p.lo[d] + p.hi[d]), 0.5 * (lo[d] + hi[d]), 1e-12);
    }
    const GeneratedBlock g = make_interface_mesh(p);  // whole cells: accepted
    check_face_roles(g);
  }
  EXPECT_THROW(size_interface_mesh(lo, hi, 0.0, 1.0), InputError);
}

TEST(Background, UniformCoreStretchedToTheBoxFaces) {
  BackgroundParams p;
  p.core_lo = {-2.0, -3.0, -1.0};
  p.core_hi = {2.0, 1.0, 1.0};
  p.core_spacing = 0.25;
  p.lo = {-20.0, -13.0, -1.0};  // z: no far field below the core
  p.hi = {30.0, 11.0, 7.3};
  p.stretch = 1.2;
  p.name = "bg";
  const GeneratedBlock g = make_background(p);
  EXPECT_EQ(g.component, GridComponent::background);
  EXPECT_TRUE(all_faces(g, FaceRole::farfield));
  check_face_roles(g);
  checked_metrics(g.grid);
  for (int d = 0; d < 3; ++d) {
    const auto x = line(g.grid, d);
    EXPECT_EQ(x.front(), p.lo[d]);  // exactly on the box faces
    EXPECT_EQ(x.back(), p.hi[d]);
    const auto core_begin = std::find(x.begin(), x.end(), p.core_lo[d]);
    const auto core_end = std::find(x.begin(), x.end(), p.core_hi[d]);
    ASSERT_NE(core_begin, x.end()) << "core start not a vertex in " << d;
    ASSERT_NE(core_end, x.end()) << "core end not a vertex in " << d;
    for (auto it = core_begin; it != core_end; ++it) EXPECT_NEAR(*(it + 1) - *it, p.core_spacing, 1e-12);
    // Growth away from the core, by at most `stretch` per cell (bisection to 1e-16: 1e-12 is round-off),
    // starting from the core cell.
    for (std::size_t m = 1; m + 1 < x.size(); ++m) {
      const double a = x[m] - x[m - 1], b = x[m + 1] - x[m];
      EXPECT_LE(std::max(a / b, b / a), p.stretch + 1e-12) << "direction " << d << " cell " << m;
    }
    const double first_outer = x[1] - x[0];
    if (p.lo[d] < p.core_lo[d]) {
      EXPECT_GT(first_outer, 4.0 * p.core_spacing);  // really stretched
    }
  }
}

TEST(Background, RefusesACoreOutsideTheBoxOrNotWholeCells) {
  BackgroundParams p;
  p.core_spacing = 0.3;  // 2 / 0.3 is not whole
  EXPECT_THROW(make_background(p), InputError);
  p.core_spacing = 0.25;
  p.lo.x = -0.5;  // inside the core
  EXPECT_THROW(make_background(p), InputError);
  p.lo.x = -10.0;
  p.stretch = 0.9;
  EXPECT_THROW(make_background(p), InputError);
}

TEST(Background, PinnedSizingHoldsTheInterfaceSphereWithinTheBudget) {
  BackgroundSizing s;
  s.centre = {50.0, 1.0, -2.0};
  s.interface_radius = 80.0;
  s.store_length = 129.0;
  s.far_field_lengths = 3.0;
  s.target_cells = 200'000;
  s.stretch = 1.15;
  const BackgroundParams p = size_background(s);
  const GeneratedBlock g = make_background(p);
  const double h = p.core_spacing;
  EXPECT_LE(g.grid.cell_count(), s.target_cells);
  // Monotone search to 1e-6 in h: a count far below the budget would mean the search stopped early (the
  // count goes as h^-3; a quarter of the budget is two halvings' worth of slack).
  EXPECT_GT(g.grid.cell_count(), s.target_cells / 4);
  for (int d = 0; d < 3; ++d) {
    EXPECT_LE(p.core_lo[d], s.centre[d] - s.interface_radius - 5.0 * h + 1e-9);
    EXPECT_GE(p.core_hi[d], s.centre[d] + s.interface_radius + 5.0 * h - 1e-9);
    EXPECT_NEAR(p.core_lo[d] - p.lo[d], 3.0 * 129.0, 1e-9);
    EXPECT_NEAR(p.hi[d] - p.core_hi[d], 3.0 * 129.0, 1e-9);
  }
  // A finer interface mesh than the budget allows: the background stays at the interface spacing.
  s.min_core_spacing = 1.5 * h;
  const BackgroundParams q = size_background(s);
  EXPECT_DOUBLE_EQ(q.core_spacing, 1.5 * h);
  EXPECT_LT(make_background(q).grid.cell_count(), g.grid.cell_count());
}

namespace {

// A translating store of radius 10 about `centre` that falls 100.
BackgroundSizing translating_sizing(const Vec3& centre) {
  BackgroundSizing s;
  s.kind = BackgroundKind::translating;
  s.centre = centre;
  s.interface_radius = 10.0;
  s.store_length = 9.0;
  s.fall_distance = 100.0;
  s.far_field_lengths = 2.0;
  s.target_cells = 300'000;
  return s;
}

}  // namespace

TEST(Background, TranslatingSizingSweepsTheFallDownward) {
  BackgroundSizing s = translating_sizing({0.0, 0.0, 0.0});
  const BackgroundParams p = size_background(s);
  const double h = p.core_spacing;
  EXPECT_LE(p.core_lo.y, -100.0 - 10.0 - 5.0 * h + 1e-9);
  EXPECT_GE(p.core_hi.y, 10.0 + 5.0 * h - 1e-9);
  EXPECT_LT(p.core_hi.x - p.core_lo.x, 2.0 * (10.0 + 5.0 * h) + h + 1e-9);  // not swept across
  EXPECT_LE(make_background(p).grid.cell_count(), s.target_cells);
  s.fall_distance = 0.0;
  EXPECT_THROW(size_background(s), InputError);
}

// The drift (a translating store's drag carries it downstream, +x) widens the core on the +x side only,
// at the spacing the same budget would give; a pinned background has none.
TEST(Background, TranslatingSizingSweepsTheDriftDownstream) {
  BackgroundSizing s = translating_sizing({3.0, 0.0, 0.0});
  s.drift_distance = 40.0;
  const BackgroundParams p = size_background(s);
  const double h = p.core_spacing;
  EXPECT_GE(p.core_hi.x, 3.0 + 40.0 + 10.0 + 5.0 * h - 1e-9);
  EXPECT_LE(p.core_lo.x, 3.0 - 10.0 - 5.0 * h + 1e-9);
  EXPECT_LT(p.core_hi.x - p.core_lo.x, 40.0 + 2.0 * (10.0 + 5.0 * h) + h + 1e-9);
  EXPECT_LE(p.core_lo.y, -100.0 - 10.0 - 5.0 * h + 1e-9);
  EXPECT_LT(p.core_hi.z - p.core_lo.z, 2.0 * (10.0 + 5.0 * h) + h + 1e-9);  // not swept across
  EXPECT_LE(make_background(p).grid.cell_count(), s.target_cells);
  s.drift_distance = -1.0;
  EXPECT_THROW(size_background(s), InputError);
  s.kind = BackgroundKind::pinned;
  s.drift_distance = 40.0;
  EXPECT_THROW(size_background(s), InputError);
}

TEST(Background, RefusesAnImpossibleBudget) {
  BackgroundSizing s;
  s.interface_radius = 1.0;
  s.target_cells = 1000;  // five margin cells each side alone need 10^3
  EXPECT_THROW(size_background(s), InputError);
  s.target_cells = 0;
  EXPECT_THROW(size_background(s), InputError);
  s.target_cells = 100'000;
  s.stretch = 0.5;
  EXPECT_THROW(size_background(s), InputError);
}
