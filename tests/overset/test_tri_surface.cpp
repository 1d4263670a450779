#include "overset/tri_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "overset/solid_body.hpp"
#include "surface_fixtures.hpp"

namespace freeflight::overset {
namespace {

using testing::all_sides;
using testing::flipped;
using testing::grid_of;
using testing::surface_of;

Vec3 normal_of(const TriSurface& s, std::size_t t) {
  const auto& tri = s.triangles[t];
  return cross(s.points[tri[1]] - s.points[tri[0]], s.points[tri[2]] - s.points[tri[0]]);
}

Vec3 centroid_of(const TriSurface& s, std::size_t t) {
  const auto& tri = s.triangles[t];
  return (s.points[tri[0]] + s.points[tri[1]] + s.points[tri[2]]) / 3.0;
}

double total_area(const TriSurface& s) {
  double a = 0.0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) a += 0.5 * norm(normal_of(s, t));
  return a;
}

grid::SphereParams sphere_params() {
  grid::SphereParams p;
  p.radius = 0.5;
  p.outer_radius = 2.0;
  p.cells = {2, 12, 24};
  return p;
}

// The volume of the polyhedron inscribed by make_sphere: rings of nk-gons at polar angles pi j / nj,
// joined by quads split into triangles; computed here from its slabs would repeat the code under test,
// so the tests bound it by the sphere and compare the half body with the whole one instead.

TEST(WallSurface, BoxBlockWithSixWallsIsClosedAndEnclosesItsVolume) {
  grid::BoxParams p;
  p.lo = {0.3, -0.2, 1.1};
  p.hi = {1.3, 0.5, 2.0};
  p.cells = {3, 4, 5};
  const OversetGrid g = grid_of(grid::make_box(p), all_sides());
  const TriSurface s = surface_of(g);
  // Surface vertices of a 3 x 4 x 5 lattice: all 4*5*6 minus the 2*3*4 interior ones, each once.
  EXPECT_EQ(s.points.size(), 96u);
  EXPECT_EQ(s.triangles.size(), 4u * (3 * 4 + 4 * 5 + 3 * 5));
  EXPECT_TRUE(boundary_loops(s).empty());
  EXPECT_NO_THROW(SolidBody{s});
  // The flow is inside the block, so every normal points inwards (out of the solid, into the flow) and
  // the enclosed volume is minus the box's: 1e-12 relative is a few hundred roundings of the 188 terms.
  const double volume = 1.0 * 0.7 * 0.9;
  EXPECT_NEAR(enclosed_volume(s), -volume, 1e-12 * volume);
  EXPECT_NEAR(enclosed_volume(flipped(s)), volume, 1e-12 * volume);
  const Vec3 centre = 0.5 * (p.lo + p.hi);
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    EXPECT_GT(dot(normal_of(s, t), centre - centroid_of(s, t)), 0.0) << "triangle " << t;
  EXPECT_NEAR(total_area(s), 2.0 * (1.0 * 0.7 + 0.7 * 0.9 + 1.0 * 0.9), 1e-12);
}

TEST(WallSurface, PatchCoversOnlyItsCells) {
  grid::BoxParams p;
  p.cells = {4, 4, 4};
  OversetGrid g = grid_of(grid::make_box(p), {});
  // Half of the jmax face (i < 2); the j range of the patch is ignored.
  g.walls.push_back({grid::Side::jmax, IndexBox{{0, 0, 0}, {2, 1, 4}}});
  const TriSurface s = surface_of(g);
  EXPECT_EQ(s.triangles.size(), 2u * 2 * 4);
  EXPECT_NEAR(total_area(s), 0.5, 1e-14);
  for (const Vec3& x : s.points) EXPECT_EQ(x.y, 1.0);
  // jmax: the flow lies at lower j, so the normals point to -y.
  for (std::size_t t = 0; t < s.triangles.size(); ++t) EXPECT_LT(normal_of(s, t).y, 0.0);
  const auto loops = boundary_loops(s);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 2u * (2 + 4));
}

TEST(WallSurface, SphereWeldsItsSeamAndPolesIntoOneClosedSurface) {
  const auto p = sphere_params();
  const OversetGrid g = grid_of(grid::make_sphere(p), {grid::Side::imin});
  const TriSurface s = surface_of(g);
  // Two poles and 11 rings of 24 points; the polar quads collapse to one triangle each.
  EXPECT_EQ(s.points.size(), 2u + 11 * 24);
  EXPECT_EQ(s.triangles.size(), 2u * 24 * 12 - 2 * 24);
  EXPECT_TRUE(boundary_loops(s).empty());
  EXPECT_NO_THROW(SolidBody{s});
  // Inscribed in the sphere with normals outwards: a little less than the sphere's volume (second order
  // in the polar step pi/12: about 3 % here).
  const double sphere = 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius, 3);
  const double v = enclosed_volume(s);
  EXPECT_LT(v, sphere);
  EXPECT_GT(v, 0.96 * sphere);
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    EXPECT_GT(dot(normal_of(s, t), centroid_of(s, t)), 0.0) << "triangle " << t;
}

TEST(WallSurface, CylinderBlocksWeldAcrossTheirInterfacesAndCapsCloseThem) {
  grid::CylinderOGridParams p;
  p.radius = 0.5;
  p.outer_radius = 3.0;
  p.span = 0.4;
  p.cells = {16, 4, 3};
  p.blocks = 4;
  std::vector<OversetGrid> grids;
  for (int b = 0; b < p.blocks; ++b) {
    p.block = b;
    p.name = "cyl" + std::to_string(b);
    grids.push_back(grid_of(grid::make_cylinder_block(p), {grid::Side::jmin}));
  }
  std::vector<const OversetGrid*> ptrs;
  for (const auto& g : grids) ptrs.push_back(&g);
  TriSurface s = wall_surface(ptrs);
  // One ring of 16 points per k level: the four blocks share their interface columns.
  EXPECT_EQ(s.points.size(), 16u * 4);
  const auto loops = boundary_loops(s);
  ASSERT_EQ(loops.size(), 2u);  // the two ends z = 0 and z = span
  for (const auto& loop : loops) EXPECT_EQ(loop.size(), 16u);
  EXPECT_THROW(SolidBody{s}, std::invalid_argument);
  EXPECT_EQ(cap_boundary_loops(s), 2);
  EXPECT_TRUE(boundary_loops(s).empty());
  EXPECT_NO_THROW(SolidBody{s});
  // A prism on the inscribed 16-gon; the caps are planar, so the volume is exact up to rounding.
  const int n = p.cells[0];
  const double prism = 0.5 * n * p.radius * p.radius * std::sin(2.0 * std::numbers::pi / n) * p.span;
  EXPECT_NEAR(enclosed_volume(s), prism, 1e-12 * prism);
}

TEST(WallSurface, CappedHalfSphereEnclosesHalfTheSphere) {
  const auto p = sphere_params();
  const OversetGrid whole = grid_of(grid::make_sphere(p), {grid::Side::imin});
  const double v_whole = enclosed_volume(surface_of(whole));
  // The half y >= 0 (azimuth 0 to pi): open on the symmetry plane y = 0 in one loop.
  OversetGrid half = grid_of(grid::make_sphere(p), {});
  half.walls.push_back({grid::Side::imin, IndexBox{{0, 0, 0}, {1, p.cells[1], p.cells[2] / 2}}});
  TriSurface s = surface_of(half);
  const auto loops = boundary_loops(s);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 2u * p.cells[1]);  // the meridians at azimuth 0 and pi, joined at the poles
  EXPECT_EQ(cap_boundary_loops(s), 1);
  EXPECT_NO_THROW(SolidBody{s});
  // The cap is planar (y = 0): exactly half the triangulated sphere, up to rounding of the sums; and
  // within the discretisation error (3 %, as for the whole sphere) of the analytic half sphere.
  EXPECT_NEAR(enclosed_volume(s), 0.5 * v_whole, 1e-12 * v_whole);
  const double half_sphere = 2.0 / 3.0 * std::numbers::pi * std::pow(p.radius, 3);
  EXPECT_NEAR(enclosed_volume(s), half_sphere, 0.04 * half_sphere);
}

TEST(TriSurface, SheetClosesAnOpenBoxAfterWelding) {
  grid::BoxParams p;
  p.lo = {-1.0, 2.0, 0.5};
  p.hi = {0.0, 2.5, 1.25};
  p.cells = {3, 2, 4};
  const grid::StructuredBlock block = grid::make_box(p);
  // Walls everywhere but kmax; the sheet is the kmax face, ordered so that its normal points to -z
  // (into the block, as the other walls' normals do): j fastest then i reverses e_i x e_j.
  const OversetGrid g = grid_of(
      block, {grid::Side::imin, grid::Side::imax, grid::Side::jmin, grid::Side::jmax, grid::Side::kmin});
  TriSurface s = surface_of(g);
  EXPECT_EQ(boundary_loops(s).size(), 1u);
  std::vector<Vec3> sheet;
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; j <= 2; ++j) sheet.push_back(block.vertex(i, j, 4));
  const TriSurface cap = sheet_surface(sheet, 3, 4);
  EXPECT_EQ(cap.triangles.size(), 2u * 2 * 3);
  for (std::size_t t = 0; t < cap.triangles.size(); ++t) EXPECT_LT(normal_of(cap, t).z, 0.0);
  append(s, cap);
  EXPECT_THROW(SolidBody{s}, std::invalid_argument);  // not yet joined: duplicate points
  weld(s, 1e-9);
  EXPECT_TRUE(boundary_loops(s).empty());
  EXPECT_NO_THROW(SolidBody{s});
  EXPECT_NEAR(enclosed_volume(s), -1.0 * 0.5 * 0.75, 1e-12);
  EXPECT_THROW(sheet_surface(sheet, 5, 3), std::invalid_argument);
}

TEST(TriSurface, ClosingSheetTakesTheWallsOrientation) {
  grid::BoxParams p;
  p.cells = {2, 3, 2};
  const grid::StructuredBlock block = grid::make_box(p);
  using grid::Side;
  TriSurface s = surface_of(grid_of(block, {Side::imin, Side::imax, Side::jmin, Side::jmax, Side::kmin}));
  const std::size_t walls = s.triangles.size();
  // The kmax face with i fastest: normal +z, against the walls (which face into the block, -z there).
  std::vector<Vec3> sheet;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 2; ++i) sheet.push_back(block.vertex(i, j, 2));
  append(s, sheet_surface(sheet, 3, 4));
  weld(s, 1e-9);
  EXPECT_THROW(SolidBody{s}, std::invalid_argument);  // closed, but walked the same way at the seam
  EXPECT_EQ(orient_consistently(s), 2 * 2 * 3);       // exactly the sheet's triangles flip
  for (std::size_t t = walls; t < s.triangles.size(); ++t) EXPECT_LT(normal_of(s, t).z, 0.0);
  EXPECT_NO_THROW(SolidBody{s});
  EXPECT_NEAR(enclosed_volume(s), -1.0, 1e-12);
  EXPECT_EQ(orient_consistently(s), 0);
}

}  // namespace
}  // namespace freeflight::overset
