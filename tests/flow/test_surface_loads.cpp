// Pressure loads on wall regions (flow/surface_loads.hpp): a uniform pressure on a closed wall gives
// zero force and moment to round-off (sphere, curved box), a linear pressure gives the buoyancy of the
// enclosed volume exactly on a uniform box, moving the moment point obeys M_b = M_a + (a - b) x F to
// round-off, and only regions tagged with a body count, each in its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "flow/block_pose.hpp"
#include "flow/gas.hpp"
#include "flow/solver.hpp"
#include "flow/surface_loads.hpp"
#include "flow/wall_faces.hpp"
#include "flow_test_grids.hpp"
#include "grid/generators.hpp"

namespace freeflight::flow {
namespace {

constexpr double gam = 1.4;
constexpr double p_inf = 1.0 / gam;

FlowBlock block(const grid::StructuredBlock& g, std::vector<BoundaryRegion> regions) {
  FlowBlock fb;
  fb.grid = g;
  fb.boundaries = std::move(regions);
  initialise_block(fb, freestream_primitive(0.5, 0.0, 0.0, gam), gam);
  return fb;
}

// p(x) at every cell centroid, ghosts included (the wall state is the mean of a cell and its ghost).
void set_pressure(FlowBlock& fb, const std::function<double(const Vec3&)>& p) {
  for_each_index(fb.w.layout().with_ghosts(),
                 [&](int i, int j, int k) { fb.w(i, j, k, p_p) = p(fb.metrics.centroid(i, j, k)); });
}

WallLoads loads_of(const FlowBlock& fb, const Vec3& point, double p_ref = p_inf) {
  std::vector<WallLoads> l(1);
  const Vec3 pts[1] = {point};
  accumulate_wall_loads(fb, p_ref, pts, l);
  return l[0];
}

std::vector<BoundaryRegion> walls_all_round(std::array<int, 3> n, int body) {
  std::vector<BoundaryRegion> v = testing::all_round(BcKind::tangent_wall, n);
  for (BoundaryRegion& r : v) r.body = body;
  return v;
}

TEST(SurfaceLoads, UniformPressureOnASphereGivesNoForceNorMoment) {
  grid::SphereParams sp;
  sp.radius = 0.5;
  sp.cells = {4, 12, 16};
  const grid::StructuredBlock g = grid::make_sphere(sp);
  FlowBlock fb = block(g, {{BcKind::tangent_wall, Side::imin, IndexBox{{0, 0, 0}, sp.cells}, 0}});
  set_pressure(fb, [](const Vec3&) { return 0.9; });
  const WallLoads l = loads_of(fb, {0.3, -0.2, 0.1});
  const double scale = (0.9 - p_inf) * l.area;  // what one side alone would feel
  EXPECT_LE(norm(l.force), 1e-14 * scale);
  EXPECT_LE(norm(l.moment), 1e-14 * scale);
  // The inscribed polyhedron's area, a little below the sphere's.
  EXPECT_NEAR(l.area, M_PI, 0.05 * M_PI);
  EXPECT_LT(l.area, M_PI);
}

TEST(SurfaceLoads, UniformPressureOnACurvedClosedWallGivesNoForceNorMoment) {
  const std::array<int, 3> n{6, 5, 4};
  FlowBlock fb = block(testing::perturbed_box(n), walls_all_round(n, 0));
  set_pressure(fb, [](const Vec3&) { return 1.3; });
  const WallLoads l = loads_of(fb, {2.0, 1.0, -1.0});
  const double scale = (1.3 - p_inf) * l.area;
  EXPECT_LE(norm(l.force), 1e-14 * scale);
  EXPECT_LE(norm(l.moment), 2e-14 * scale * 3.0);  // arm up to about 3 from the point
}

// Fluid inside a box, walls all round: p = p0 + g . x pushes the walls with the net force g V (the
// walls hold the fluid's weight), exactly on a uniform box (the face value, the mean of two centroids
// mirrored about the face, is the exact p at the face centre), and no moment about the box centre.
TEST(SurfaceLoads, LinearPressureInABoxGivesItsBuoyancy) {
  grid::BoxParams bp;
  bp.lo = {0.0, 0.0, 0.0};
  bp.hi = {1.0, 2.0, 0.5};
  bp.cells = {4, 6, 3};
  FlowBlock fb = block(grid::make_box(bp), walls_all_round(bp.cells, 0));
  const Vec3 g{0.3, -0.2, 0.5};
  set_pressure(fb, [&](const Vec3& x) { return 0.8 + dot(g, x); });
  const double volume = 1.0;
  const Vec3 centre{0.5, 1.0, 0.25};
  const WallLoads l = loads_of(fb, centre);
  EXPECT_LE(norm(l.force - volume * g), 1e-14);
  EXPECT_LE(norm(l.moment), 1e-14);
  EXPECT_NEAR(l.area, 2.0 * (2.0 + 0.5 + 1.0), 1e-13);
}

TEST(SurfaceLoads, MomentsAboutTwoPointsDifferByTheLeverOfTheForce) {
  const std::array<int, 3> n{6, 5, 4};
  FlowBlock fb = block(testing::perturbed_box(n), walls_all_round(n, 0));
  set_pressure(fb, [](const Vec3& x) { return 0.7 + 0.2 * std::sin(2.0 * x.x) * x.y + 0.1 * x.z * x.z; });
  const Vec3 a{0.1, 0.2, 0.3}, b{-1.5, 2.5, 0.7};
  const WallLoads la = loads_of(fb, a), lb = loads_of(fb, b);
  ASSERT_GT(norm(la.force), 0.01);  // a force to move, not round-off
  EXPECT_EQ(la.force, lb.force);
  const Vec3 expected = la.moment + cross(a - b, la.force);
  EXPECT_LE(norm(lb.moment - expected), 1e-14 * norm(la.force) * 4.0);
}

TEST(SurfaceLoads, OnlyTaggedWallsCountEachInItsBody) {
  const std::array<int, 3> n{4, 4, 4};
  const IndexBox all{{0, 0, 0}, n};
  FlowBlock fb = block(testing::perturbed_box(n), {{BcKind::tangent_wall, Side::jmin, all, 1},
                                                   {BcKind::tangent_wall, Side::jmax, all, 0},
                                                   {BcKind::tangent_wall, Side::imin, all, -1},
                                                   {BcKind::symmetry, Side::imax, all, 0},
                                                   {BcKind::farfield, Side::kmin, all, 1}});
  set_pressure(fb, [](const Vec3& x) { return 0.9 + 0.1 * x.x; });
  std::vector<WallLoads> l(2);
  const Vec3 pts[2] = {{0, 0, 0}, {1, 1, 1}};
  accumulate_wall_loads(fb, p_inf, pts, l);
  // Each body's loads are those of its own wall region alone.
  const auto region = [&](Side s, int body) {
    FlowBlock one = fb;
    one.boundaries = {{BcKind::tangent_wall, s, all, 0}};
    return loads_of(one, pts[body]);
  };
  const WallLoads top = region(Side::jmax, 0), bottom = region(Side::jmin, 1);
  EXPECT_EQ(l[0].force, top.force);
  EXPECT_EQ(l[0].moment, top.moment);
  EXPECT_EQ(l[1].force, bottom.force);
  EXPECT_EQ(l[1].moment, bottom.moment);
  EXPECT_GT(norm(top.force), 0.1);
  // The jmin wall pushes the body below it down (-y) for p > p_ref; the jmax wall up.
  EXPECT_LT(bottom.force.y, 0.0);
  EXPECT_GT(top.force.y, 0.0);

  // A second call adds to what is there.
  accumulate_wall_loads(fb, p_inf, pts, l);
  EXPECT_DOUBLE_EQ(l[0].area, 2.0 * top.area);
}

// The faces of a wall whose cells do not solve (a fin's root inside the body: holes; the strip next to
// it: receivers) count in no loads; the surface output marks them (in_loads) alike.
TEST(SurfaceLoads, WallFacesOfReceiversAndHolesCountInNoLoads) {
  const std::array<int, 3> n{4, 3, 2};
  const IndexBox all{{0, 0, 0}, n};
  FlowBlock fb = block(testing::perturbed_box(n), {{BcKind::tangent_wall, Side::jmin, all, 0}});
  set_pressure(fb, [](const Vec3& x) { return 0.9 + 0.1 * x.x + 0.05 * x.z; });
  const WallLoads every = loads_of(fb, {0, 0, 0});
  double kept_area = 0.0;
  for_each_wall_face(fb, [&](const WallFace& f) {
    if (f.cell[0] != 1) kept_area += norm(f.s_into_fluid);
  });
  // Cell (1, 0, 0) a receiver, (1, 0, 1) a hole: the other six faces count.
  fb.grid.iblank()(1, 0, 0) = grid::iblank_fringe;
  fb.grid.iblank()(1, 0, 1) = grid::iblank_hole;
  int counted = 0;
  for_each_wall_face(fb, [&](const WallFace& f) {
    EXPECT_EQ(counts_in_loads(f), f.cell[0] != 1) << f.cell[0] << " " << f.cell[2];
    counted += counts_in_loads(f) ? 1 : 0;
  });
  EXPECT_EQ(counted, 6);
  const WallLoads kept = loads_of(fb, {0, 0, 0});
  EXPECT_NEAR(kept.area, kept_area, 1e-14);
  EXPECT_LT(kept.area, every.area);
  EXPECT_GT(norm(kept.force - every.force), 1e-3);
  // A tagged wall of no body (body -1) counts nowhere, whatever its cells.
  fb.boundaries[0].body = -1;
  for_each_wall_face(fb, [&](const WallFace& f) { EXPECT_FALSE(counts_in_loads(f)); });
}

TEST(SurfaceLoads, RefusesABodyBeyondTheListAndMismatchedSpans) {
  const std::array<int, 3> n{2, 2, 2};
  FlowBlock fb = block(testing::perturbed_box(n), {{BcKind::tangent_wall, Side::jmin, {{0, 0, 0}, n}, 2}});
  std::vector<WallLoads> l(2);
  const Vec3 pts[2] = {};
  EXPECT_THROW(accumulate_wall_loads(fb, p_inf, pts, l), std::invalid_argument);
  EXPECT_THROW(accumulate_wall_loads(fb, p_inf, std::span<const Vec3>(pts, 1), l), std::invalid_argument);
}

// At rest under a uniform pressure the solver's wall flux carries exactly that pressure: the wall_flux
// loads equal the face-state loads on the low (jmin) and the high (jmax) side alike.
TEST(SurfaceLoads, WallFluxPressureAtRestIsThePressure) {
  const std::array<int, 3> n{4, 3, 3};
  std::vector<BoundaryRegion> regions = testing::all_round(BcKind::tangent_wall, n);
  regions[2].body = 0;  // jmin
  regions[3].body = 1;  // jmax
  FlowBlock fb = block(testing::perturbed_box(n), regions);
  const Vec5 rest{1.0, 0.0, 0.0, 0.0, 0.9};
  for_each_index(fb.w.layout().with_ghosts(), [&](int i, int j, int k) { put5(fb.w, i, j, k, rest); });
  for_each_index(fb.q.layout().with_ghosts(),
                 [&](int i, int j, int k) { put5(fb.q, i, j, k, to_conserved(rest, gam)); });
  apply_boundaries(fb, rest, gam);
  Numerics num;
  num.flux.gamma = gam;
  compute_residual(fb, num);
  std::vector<WallLoads> state(2), flux(2);
  const Vec3 pts[2] = {{0.1, 0.2, 0.3}, {1.0, -1.0, 0.5}};
  accumulate_wall_loads(fb, p_inf, pts, state, WallPressure::face_state);
  accumulate_wall_loads(fb, p_inf, pts, flux, WallPressure::wall_flux);
  for (int b = 0; b < 2; ++b) {
    EXPECT_GT(norm(state[b].force), 0.1);
    EXPECT_LE(norm(flux[b].force - state[b].force), 1e-14);
    EXPECT_LE(norm(flux[b].moment - state[b].moment), 1e-14);
  }
}

// The wall faces' fluxes alone (compute_wall_face_fluxes, what the loads of a free flight read) are the
// full residual's on those faces bit for bit, on a curved moving block in a non-uniform flow; the other
// faces are not touched.
TEST(SurfaceLoads, WallFaceFluxesAreTheResidualsOnTheWalls) {
  const std::array<int, 3> n{9, 7, 6};
  std::vector<BoundaryRegion> regions = testing::all_round(BcKind::farfield, n);
  regions[0].kind = BcKind::tangent_wall;  // imin: a register-wide line of one face
  regions[3].kind = BcKind::tangent_wall;  // jmax: whole i-lines
  regions[3].cells.hi[0] = 7;              // part of it
  FlowBlock fb = block(testing::perturbed_box(n), regions);
  GridPose p;
  p.pose = RigidTransform::rotation_about(rotation_matrix({0.1, -0.3, 0.2}, 1.0), {0.2, 0.1, 0.0});
  p.velocity = {-0.4, 0.1, 0.05};
  p.omega = {0.1, -0.3, 0.2};
  set_grid_pose(fb, p);
  for_each_index(fb.q.layout().with_ghosts(), [&](int i, int j, int k) {
    const Vec3 x = fb.metrics.centroid(i, j, k);
    const Vec5 w{1.0 + 0.1 * std::sin(3 * x.x), 0.5 + 0.1 * x.y, 0.05 * x.z, -0.1 * x.x,
                 0.7 + 0.05 * std::cos(x.y)};
    put5(fb.q, i, j, k, to_conserved(w, gam));
  });
  Numerics num;
  num.flux.gamma = gam;
  const Vec5 w_inf = freestream_primitive(0.5, 0.0, 0.0, gam);
  compute_primitives(fb, gam);
  apply_boundaries(fb, w_inf, gam);
  compute_residual(fb, num);
  const std::array<GhostedArray<double>, 3> full = fb.face_flux;
  for (int d = 0; d < 3; ++d)
    std::fill(fb.face_flux[d].storage().begin(), fb.face_flux[d].storage().end(), -7.0);
  compute_wall_face_fluxes(fb, num);
  std::size_t walls = 0;
  for (int d = 0; d < 3; ++d)
    for_each_index(fb.face_flux[d].layout().with_ghosts(), [&](int i, int j, int k) {
      const bool wall = (d == 0 && i == 0 && j >= 0 && j < n[1] && k >= 0 && k < n[2]) ||
                        (d == 1 && j == n[1] && i >= 0 && i < 7 && k >= 0 && k < n[2]);
      walls += wall;
      for (int c = 0; c < 5; ++c) {
        if (wall)
          ASSERT_EQ(fb.face_flux[d](i, j, k, c), full[d](i, j, k, c))
              << d << " " << i << " " << j << " " << k;
        else
          ASSERT_EQ(fb.face_flux[d](i, j, k, c), -7.0) << d << " " << i << " " << j << " " << k;
      }
    });
  EXPECT_EQ(walls, std::size_t(n[1] * n[2] + 7 * n[2]));
}

// The wall state is the mean of the cell and its ghost; its velocity relative to the wall is that mean.
TEST(SurfaceLoads, WallFaceStateIsTheMeanOfCellAndGhost) {
  const std::array<int, 3> n{3, 3, 2};
  FlowBlock fb = block(testing::perturbed_box(n), {{BcKind::tangent_wall, Side::kmax, {{0, 0, 0}, n}, 0}});
  for_each_index(fb.w.layout().with_ghosts(), [&](int i, int j, int k) {
    put5(fb.w, i, j, k, {1.0 + 0.1 * k, 0.2 * i, 0.1 * j, 0.3 * k, 0.7 + 0.05 * (i + j + k)});
  });
  int faces = 0;
  for_each_wall_face(fb, [&](const WallFace& f) {
    ++faces;
    EXPECT_EQ(f.cell[2], 1);
    EXPECT_EQ(f.ghost[2], 2);
    EXPECT_EQ(f.face[2], 2);
    EXPECT_DOUBLE_EQ(f.w[p_p],
                     0.5 * (fb.w(f.cell[0], f.cell[1], 1, p_p) + fb.w(f.cell[0], f.cell[1], 2, p_p)));
    EXPECT_LT(f.s_into_fluid.z, 0.0);  // a high side: the fluid lies below
    const Vec3 expected_v{0.2 * f.cell[0], 0.1 * f.cell[1], 0.45};
    const double a = std::sqrt(gam * f.w[p_p] / f.w[p_rho]);
    EXPECT_NEAR(relative_mach(f, gam), norm(expected_v) / a, 1e-14);  // grid at rest
  });
  EXPECT_EQ(faces, 9);
}

}  // namespace
}  // namespace freeflight::flow
