#include "overset/solid_body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "surface_fixtures.hpp"

namespace freeflight::overset {
namespace {

using testing::all_sides;
using testing::flipped;
using testing::grid_of;
using testing::solid_box;
using testing::surface_of;

const char* name(PointSide s) {
  return s == PointSide::inside ? "inside" : (s == PointSide::outside ? "outside" : "on_surface");
}

// The analytic answer for an axis-aligned box: on its boundary, strictly inside or outside.
PointSide box_side(const Vec3& lo, const Vec3& hi, const Vec3& p) {
  bool in = true, on = false;
  for (int d = 0; d < 3; ++d) {
    if (p[d] < lo[d] || p[d] > hi[d]) in = false;
    if (p[d] == lo[d] || p[d] == hi[d]) on = true;
  }
  if (!in) return PointSide::outside;
  return on ? PointSide::on_surface : PointSide::inside;
}

::testing::AssertionResult has_side(const SolidBody& body, const Vec3& p, PointSide expected) {
  const PointSide got = body.classify(p);
  if (got == expected) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << p.x << ", " << p.y << ", " << p.z << ") is " << name(got)
                                       << ", expected " << name(expected);
}

TEST(SolidBody, UnitCubeFacesEdgesVerticesAndNearPoints) {
  const SolidBody cube(solid_box({0, 0, 0}, {1, 1, 1}, {4, 4, 4}));
  using P = PointSide;
  // The lattice is 0.25: y, z = 0.5 is a vertex row, y = z inside a quad its diagonal edge, so these
  // rays pass exactly through vertices and edges of the triangulation.
  EXPECT_TRUE(has_side(cube, {0.5, 0.5, 0.5}, P::inside));
  EXPECT_TRUE(has_side(cube, {0.3, 0.25, 0.75}, P::inside));
  EXPECT_TRUE(has_side(cube, {0.3, 0.3, 0.3}, P::inside));
  EXPECT_TRUE(has_side(cube, {0.9, 0.6, 0.35}, P::inside));
  EXPECT_TRUE(has_side(cube, {-0.5, 0.5, 0.5}, P::outside));  // enters and leaves through vertices
  EXPECT_TRUE(has_side(cube, {-0.5, 0.3, 0.3}, P::outside));  // ... through diagonals
  EXPECT_TRUE(has_side(cube, {-0.5, 0.0, 0.5}, P::outside));  // grazes the face y = 0 in its plane
  EXPECT_TRUE(has_side(cube, {-0.5, 0.0, 0.0}, P::outside));  // along a cube edge
  EXPECT_TRUE(has_side(cube, {-0.5, 1.0, 1.0}, P::outside));
  EXPECT_TRUE(has_side(cube, {0.5, 1.5, 0.5}, P::outside));     // outside bounds()
  EXPECT_TRUE(has_side(cube, {0.5, 0.5, 0.0}, P::on_surface));  // faces
  EXPECT_TRUE(has_side(cube, {0.3, 0.0, 0.7}, P::on_surface));
  EXPECT_TRUE(has_side(cube, {1.0, 0.3, 0.3}, P::on_surface));  // on a diagonal edge of the face x = 1
  EXPECT_TRUE(has_side(cube, {0.5, 0.0, 0.0}, P::on_surface));  // cube edges
  EXPECT_TRUE(has_side(cube, {1.0, 1.0, 0.5}, P::on_surface));
  EXPECT_TRUE(has_side(cube, {0.0, 0.0, 0.0}, P::on_surface));  // cube vertices
  EXPECT_TRUE(has_side(cube, {1.0, 1.0, 1.0}, P::on_surface));
  // 1e-6 relative to the size: far beyond the default on-surface tolerance (1e-10), so these are decided by
  // the crossings, here along rays through vertices.
  const double d = 1e-6;
  EXPECT_TRUE(has_side(cube, {1.0 - d, 0.5, 0.5}, P::inside));
  EXPECT_TRUE(has_side(cube, {1.0 + d, 0.5, 0.5}, P::outside));
  EXPECT_TRUE(has_side(cube, {d, 0.5, 0.5}, P::inside));
  EXPECT_TRUE(has_side(cube, {-d, 0.5, 0.5}, P::outside));
  EXPECT_TRUE(has_side(cube, {0.5, 0.5, d}, P::inside));
  EXPECT_TRUE(has_side(cube, {0.5, 0.5, -d}, P::outside));
  EXPECT_TRUE(has_side(cube, {d, d, d}, P::inside));
  EXPECT_TRUE(has_side(cube, {-d, d, d}, P::outside));
  EXPECT_TRUE(has_side(cube, {0.5, 1.0 - d, 1.0 - d}, P::inside));
  EXPECT_TRUE(has_side(cube, {0.5, 1.0 + d, 1.0 - d}, P::outside));
  // A larger tolerance turns the near points into surface points.
  const SolidBody loose(solid_box({0, 0, 0}, {1, 1, 1}, {4, 4, 4}), 1e-5);
  EXPECT_TRUE(has_side(loose, {1.0 - d, 0.5, 0.5}, P::on_surface));
  EXPECT_TRUE(has_side(loose, {-d, 0.5, 0.5}, P::on_surface));
  EXPECT_TRUE(has_side(loose, {0.5, 0.5, 0.5}, P::inside));
}

TEST(SolidBody, BoxLatticeAndVertexRaysMatchTheAnalyticAnswer) {
  // Not dyadic: vertex coordinates carry rounding, and a ray through a vertex must still count once.
  const TriSurface s = solid_box({0.1, -0.3, 0.7}, {1.3, 0.4, 1.6}, {5, 3, 7});
  const SolidBody body(s);
  // The generator's faces lie at lo + (hi - lo) * 1, which may differ from hi by a rounding: the
  // analytic box is the triangulated one.
  const Vec3 lo = body.bounds().lo, hi = body.bounds().hi;
  int checked = 0;
  // Rays through every surface vertex (the query has the vertex's y, z), from inside and outside.
  for (const Vec3& v : s.points) {
    for (double x : {lo.x - 0.2, lo.x + 0.01, 0.5 * (lo.x + hi.x), hi.x - 0.01, hi.x + 0.2}) {
      const Vec3 p{x, v.y, v.z};
      EXPECT_TRUE(has_side(body, p, box_side(lo, hi, p)));
      ++checked;
    }
  }
  // A lattice that includes the box's own faces and many of its vertex rows.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int n = 0; n < 4000; ++n) {
    const Vec3 p{lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng), lo.z + (hi.z - lo.z) * u(rng)};
    EXPECT_TRUE(has_side(body, p, box_side(lo, hi, p)));
  }
  EXPECT_GT(checked, 100);
  // The surface's own vertices are on it.
  for (const Vec3& v : s.points) EXPECT_TRUE(has_side(body, v, PointSide::on_surface));
}

TEST(SolidBody, RotatedOffsetCubeThroughItsVertices) {
  // A generic rotation and a far offset: vertex coordinates are rounded, triangles are seen at odd
  // angles, and rays through vertices meet them in every configuration.
  const double a = 0.7, b = -0.4, c = 1.1;
  const Vec3 r0{std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), -std::sin(b)};
  const Vec3 t0{-std::sin(a), std::cos(a), 0.0};
  const Vec3 r1 = normalized(std::cos(c) * t0 + std::sin(c) * cross(r0, t0));
  const Vec3 r2 = cross(r0, r1);  // (r0, r1, r2): an orthonormal right-handed frame
  const Vec3 offset{1e3, -2e3, 5e2};
  TriSurface s = solid_box({0, 0, 0}, {1, 1, 1}, {3, 3, 3});
  for (Vec3& x : s.points) x = offset + x.x * r0 + x.y * r1 + x.z * r2;
  const SolidBody cube(s);
  // Analytic: the local coordinates; points within 1e-8 of a face (far above the rounding of 1e-13
  // here and the surface tolerance 1.7e-10) are left out.
  auto expected = [&](const Vec3& q, bool& clear) {
    const Vec3 d = q - offset;
    const Vec3 l{dot(d, r0), dot(d, r1), dot(d, r2)};
    bool in = true;
    double margin = 1e300;
    for (int k = 0; k < 3; ++k) {
      if (l[k] < 0.0 || l[k] > 1.0) in = false;
      margin = std::min({margin, std::abs(l[k]), std::abs(l[k] - 1.0)});
    }
    // More than 1e-8 from every face plane: more than 1e-8 from the surface, inside or out.
    clear = margin > 1e-8;
    return in ? PointSide::inside : PointSide::outside;
  };
  int checked = 0;
  for (const Vec3& v : s.points)
    for (double dx : {-1.9, -0.7, -0.25, 0.25, 0.7, 1.9}) {
      const Vec3 q{v.x + dx, v.y, v.z};
      bool clear = false;
      const PointSide e = expected(q, clear);
      if (!clear) continue;
      EXPECT_TRUE(has_side(cube, q, e));
      ++checked;
    }
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 centre = offset + 0.5 * (r0 + r1 + r2);
  for (int n = 0; n < 3000; ++n) {
    const Vec3 q = centre + Vec3{u(rng), u(rng), u(rng)};
    bool clear = false;
    const PointSide e = expected(q, clear);
    if (!clear) continue;
    EXPECT_TRUE(has_side(cube, q, e));
    ++checked;
  }
  EXPECT_GT(checked, 2000);
  for (const Vec3& v : s.points) EXPECT_TRUE(has_side(cube, v, PointSide::on_surface));
}

TEST(SolidBody, OrientationDoesNotChangeTheAnswer) {
  // The box block's walls face into the block; the parity of crossings does not depend on it.
  grid::BoxParams p;
  p.cells = {3, 3, 3};
  const SolidBody inward(surface_of(grid_of(grid::make_box(p), all_sides())));
  EXPECT_EQ(inward.classify({0.5, 0.5, 0.5}), PointSide::inside);
  EXPECT_EQ(inward.classify({1.5, 0.5, 0.5}), PointSide::outside);
  EXPECT_EQ(inward.classify({-0.5, 1.0 / 3.0, 2.0 / 3.0}), PointSide::outside);
}

TEST(SolidBody, SphereAlongRingsThroughVertices) {
  grid::SphereParams p;
  p.radius = 0.5;
  p.outer_radius = 2.0;
  p.cells = {1, 12, 24};
  const TriSurface s = surface_of(grid_of(grid::make_sphere(p), {grid::Side::imin}));
  const SolidBody sphere(s);
  using P = PointSide;
  EXPECT_TRUE(
      has_side(sphere, {0, 0, 0}, P::inside));  // the ray along y = z = 0 leaves through the equator vertex
  EXPECT_TRUE(has_side(sphere, {0, 0, 0.5}, P::on_surface));  // a pole
  EXPECT_TRUE(has_side(sphere, {-0.2, 0, 0.5}, P::outside));  // the ray through the pole, tangent there
  EXPECT_TRUE(has_side(sphere, {0, 0, 0.5 - 1e-6}, P::inside));
  EXPECT_TRUE(has_side(sphere, {0, 0, -0.5 - 1e-6}, P::outside));
  // The ring at polar angle theta is a 24-gon in its plane with vertices at azimuth 0 and pi, both with
  // y = 0: along y = 0 in that plane the polyhedron spans exactly -r sin theta .. r sin theta, and the
  // ray from any such point runs through a vertex (two for the outside ones).
  for (int j = 1; j < p.cells[1]; ++j) {
    Vec3 ring{};
    bool found = false;
    for (const Vec3& q : s.points)
      if (q.y == 0.0 && q.x > 0.0 && std::abs(std::acos(q.z / p.radius) - M_PI * j / p.cells[1]) < 1e-9) {
        ring = q;
        found = true;
      }
    ASSERT_TRUE(found) << "ring " << j;
    const double r = ring.x, z = ring.z;
    for (double f : {-(1 + 1e-6), -(1 - 1e-6), -0.5, 0.0, 0.3, 1 - 1e-6, 1 + 1e-6, 1.5}) {
      const P expected = std::abs(f) < 1.0 ? P::inside : P::outside;
      EXPECT_TRUE(has_side(sphere, {f * r, 0.0, z}, expected));
    }
    EXPECT_TRUE(has_side(sphere, {r, 0.0, z}, P::on_surface));
    EXPECT_TRUE(has_side(sphere, {-r, 0.0, z}, P::on_surface));
  }
}

TEST(SolidBody, SphereVolumeByLatticeProbes) {
  grid::SphereParams p;
  p.radius = 0.5;
  p.outer_radius = 2.0;
  p.cells = {1, 16, 32};
  const TriSurface s = surface_of(grid_of(grid::make_sphere(p), {grid::Side::imin}));
  const SolidBody sphere(s);
  // A lattice of spacing h aligned with the axes through the centre: the planes x, y, z = 0 hold the
  // seam, the poles and the equator, so many rays pass through vertices and edges. The lattice volume
  // converges like h (surface area x h / N^...); 0.5 % holds at 64 points per diameter.
  const int n = 64;
  const double h = 2.0 * p.radius / n;
  int inside = 0;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const Vec3 q{-p.radius + h * i, -p.radius + h * j, -p.radius + h * k};
        if (sphere.classify(q) == PointSide::inside) ++inside;
      }
  const double v = enclosed_volume(s);
  EXPECT_NEAR(inside * h * h * h, v, 0.005 * v);
}

TEST(SolidBody, CappedFinRoot) {
  // A thin fin whose root face (y = 0) is embedded in the store: its wall surface is open there; the cap
  // closes it in the root plane.
  grid::BoxParams p;
  p.lo = {0.0, 0.0, 0.0};
  p.hi = {1.0, 0.05, 0.3};
  p.cells = {10, 2, 4};
  using grid::Side;
  TriSurface s = flipped(
      surface_of(grid_of(grid::make_box(p), {Side::imin, Side::imax, Side::jmax, Side::kmin, Side::kmax})));
  EXPECT_THROW(SolidBody{s}, std::invalid_argument);
  ASSERT_EQ(cap_boundary_loops(s), 1);
  const SolidBody fin(s);
  EXPECT_NEAR(enclosed_volume(s), 1.0 * 0.05 * 0.3, 1e-14);
  using P = PointSide;
  EXPECT_TRUE(has_side(fin, {0.5, 0.025, 0.15}, P::inside));
  EXPECT_TRUE(has_side(fin, {0.5, 0.001, 0.15}, P::inside));    // just above the cap
  EXPECT_TRUE(has_side(fin, {0.5, -0.001, 0.15}, P::outside));  // just below: in the store, not the fin
  EXPECT_TRUE(has_side(fin, {0.5, 0.0, 0.15}, P::on_surface));  // on the cap (its centre vertex)
  EXPECT_TRUE(has_side(fin, {0.3, 0.0, 0.1}, P::on_surface));
  EXPECT_TRUE(has_side(fin, {0.5, 0.06, 0.15}, P::outside));
  EXPECT_TRUE(has_side(fin, {-0.1, 0.025, 0.15}, P::outside));  // a ray along the fin, through its vertices
  EXPECT_TRUE(has_side(fin, {0.05, 0.025, 0.15}, P::inside));
  EXPECT_TRUE(
      has_side(fin, {-0.1, 0.0, 0.15}, P::outside));  // a ray in the cap's plane, through the fan centre
  EXPECT_TRUE(has_side(fin, {0.999, 0.025, 0.299}, P::inside));
}

TEST(SolidBody, RefusesOpenAndInconsistentSurfaces) {
  TriSurface open = solid_box({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  open.triangles.pop_back();
  try {
    SolidBody{open};
    FAIL() << "an open surface was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not closed"), std::string::npos) << what;
    EXPECT_NE(what.find("edge ("), std::string::npos) << what;
  }
  TriSurface flippedone = solid_box({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  std::swap(flippedone.triangles[0][1], flippedone.triangles[0][2]);
  try {
    SolidBody{flippedone};
    FAIL() << "an inconsistently oriented surface was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("oriented"), std::string::npos) << e.what();
  }
  const SolidBody empty;
  EXPECT_EQ(empty.classify({0, 0, 0}), PointSide::outside);
}

}  // namespace
}  // namespace freeflight::overset
