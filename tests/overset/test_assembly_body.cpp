// Overset assembly with a body: a sphere grid in a background box (hole cut, fringes around the hole,
// exact linear interpolation, fresh cells when the sphere moves) and the refusals of the constructor.
#include <gtest/gtest.h>

#include <stdexcept>

#include "assembly_cases.hpp"
#include "core/quat.hpp"

using namespace freeflight;
using namespace freeflight::overset;
using namespace freeflight::overset::testing;

namespace {

constexpr double radius = 0.5;

// Background [-2.5, 2.5]^3, h = 0.25 (cell centres at +-0.125, +-0.375, ...); sphere r in [0.5, 1.5].
Assembler sphere_case(std::vector<grid::BlockInterface>* seam_out = nullptr) {
  std::vector<OversetGrid> g;
  g.push_back(box_grid({-2.5, -2.5, -2.5}, {2.5, 2.5, 2.5}, {20, 20, 20}, 0, -1, "background"));
  std::vector<grid::BlockInterface> seam;
  g.push_back(sphere_grid(radius, 1.5, {8, 16, 24}, 1, 1, seam));
  if (seam_out) *seam_out = seam;
  return Assembler(std::move(g), seam, {}, {});
}

Vec3 centre(const Assembler& a, int g, int i, int j, int k) {
  return a.grids()[std::size_t(g)].metrics0.centroid(i, j, k);
}

}  // namespace

TEST(AssemblyBody, SphereCutsItsHoleWithTwoFringeLayersAndExactDonors) {
  std::vector<grid::BlockInterface> seam;
  Assembler a = sphere_case(&seam);
  EXPECT_FALSE(seam.empty());
  const std::vector<RigidTransform> poses(2);
  const Assembly& r = a.assemble(poses);
  const auto& ib = r.iblank[0];
  const std::array<int, 3> n{20, 20, 20};
  // Background cells whose centres lie inside the sphere are holes (the polygonal wall lies inside the
  // sphere by at most r (1 - cos(pi / 16)) ~ 0.01, far less than any centre's distance to it).
  int inside = 0;
  for_each_index(IndexBox{{0, 0, 0}, n}, [&](int i, int j, int k) {
    if (norm(centre(a, 0, i, j, k)) < radius) {
      ++inside;
      ASSERT_EQ(ib(i, j, k), grid::iblank_hole) << i << " " << j << " " << k;
    }
  });
  EXPECT_EQ(inside, 32);
  // The two cells next to a cut hole along every index direction never solve.
  for_each_index(IndexBox{{0, 0, 0}, n}, [&](int i, int j, int k) {
    if (norm(centre(a, 0, i, j, k)) >= radius) return;
    for (int d = 0; d < 3; ++d)
      for (int s : {-2, -1, 1, 2}) {
        std::array<int, 3> c{i, j, k};
        c[std::size_t(d)] += s;
        ASSERT_NE(ib(c[0], c[1], c[2]), grid::iblank_active);
      }
  });
  // Every receiver lies next to a solving cell (within 2 along an index direction), and far from the
  // sphere the background solves.
  for_each_index(IndexBox{{0, 0, 0}, n}, [&](int i, int j, int k) {
    if (norm(centre(a, 0, i, j, k)) > 1.6) {
      ASSERT_EQ(ib(i, j, k), grid::iblank_active);
    }
    if (ib(i, j, k) == grid::iblank_fringe) {
      ASSERT_TRUE(next_to_active(ib, n, {i, j, k})) << i << " " << j << " " << k;
    }
  });
  // The sphere's two outer layers receive.
  for_each_index(IndexBox{{6, 0, 0}, {8, 16, 24}}, [&](int i, int j, int k) {
    ASSERT_EQ(r.iblank[1](i, j, k), grid::iblank_fringe) << i << " " << j << " " << k;
  });
  EXPECT_EQ(r.stats.orphans, 0);
  EXPECT_GT(r.stats.receivers, 0);
  // Weights reproduce x in C at every receiver's centre: Newton's tolerance in local coordinates
  // (1e-13) times the cell size.
  for (const Receiver& rc : r.receivers) {
    ASSERT_FALSE(rc.orphan);
    const Vec3 p = interpolated_position(a, poses, rc.donor);
    ASSERT_NEAR(p.x, rc.position.x, 1e-10);
    ASSERT_NEAR(p.y, rc.position.y, 1e-10);
    ASSERT_NEAR(p.z, rc.position.z, 1e-10);
    expect_field_members(a, r, rc.donor);
  }
  std::printf("[ stats    ] sphere: holes %lld receivers %lld stencils with receivers %lld\n",
              (long long)r.stats.holes, (long long)r.stats.receivers,
              (long long)r.stats.stencils_with_receivers);
  print_times("sphere", a);
}

TEST(AssemblyBody, FreshCellsAppearWhenTheSphereMoves) {
  Assembler a = sphere_case();
  std::vector<RigidTransform> poses(2);
  const std::vector<GhostedArray<int>> before = a.assemble(poses).iblank;
  poses[1] = RigidTransform::translation({0.4, 0.0, 0.0});
  const Assembly& r = a.assemble(poses);
  EXPECT_FALSE(r.fresh.empty());
  EXPECT_EQ(r.stats.fresh, std::int64_t(r.fresh.size()));
  for (const FreshCell& f : r.fresh) {
    EXPECT_EQ(f.grid, 0);
    EXPECT_EQ(before[0](f.cell[0], f.cell[1], f.cell[2]), grid::iblank_hole);
    EXPECT_NE(r.iblank[0](f.cell[0], f.cell[1], f.cell[2]), grid::iblank_hole);
    ASSERT_TRUE(f.has_donor);
    const Vec3 x = centre(a, 0, f.cell[0], f.cell[1], f.cell[2]);
    const Vec3 p = interpolated_position(a, poses, f.donor);
    EXPECT_NEAR(norm(p - x), 0.0, 1e-10);
    // At the previous call the cell's centre lay inside the sphere (it was a hole): no flow was there,
    // and Q^n's stencil is the current one; two calls hold no pose of a level before Q^n either.
    for (const Donor& l : f.level) {
      EXPECT_EQ(l.base, f.donor.base);
      EXPECT_EQ(l.weights, f.donor.weights);
    }
  }
  // Every uncovered cell is listed.
  std::size_t uncovered = 0;
  for_each_index(IndexBox{{0, 0, 0}, {20, 20, 20}}, [&](int i, int j, int k) {
    uncovered += before[0](i, j, k) == grid::iblank_hole && r.iblank[0](i, j, k) != grid::iblank_hole;
  });
  EXPECT_EQ(uncovered, r.fresh.size());
  // The background's holes moved with the sphere.
  for_each_index(IndexBox{{0, 0, 0}, {20, 20, 20}}, [&](int i, int j, int k) {
    if (norm(centre(a, 0, i, j, k) - Vec3{0.4, 0, 0}) < radius) {
      ASSERT_EQ(r.iblank[0](i, j, k), grid::iblank_hole);
    }
  });
  print_times("moving sphere (2 calls)", a);
}

// Grids of one rigid body keep their searches and hole cuts between assemblies (made in their shared
// reference frame): a sphere and a finer box around it, both on body 1, in a background. Moved, turned and
// moved again, then parted, every assembly is the one a fresh assembler makes at those poses: the same
// iblank, donors in the same cells with the same weights to round-off.
TEST(AssemblyBody, GridsOfOneBodyAssembleAsAFreshAssemblerDoes) {
  auto grids = [] {
    std::vector<OversetGrid> g;
    g.push_back(box_grid({-2.5, -2.5, -2.5}, {2.5, 2.5, 2.5}, {20, 20, 20}, 0, -1, "background"));
    std::vector<grid::BlockInterface> seam;
    g.push_back(sphere_grid(radius, 1.5, {8, 16, 24}, 1, 1, seam));
    g.push_back(inner_box({-0.9, -0.9, -0.9}, {0.9, 0.9, 0.9}, {24, 24, 24}, 2, "box"));
    g.back().body = 1;
    return std::pair{g, seam};
  };
  auto [g0, seam] = grids();
  Assembler moving(std::move(g0), seam, {}, {});
  const RigidTransform turned =
      RigidTransform::from(Quat::from_axis_angle({0.2, 1.0, 0.3}, 0.4), {0.3, -0.1, 0.05});
  const RigidTransform turned_on =
      RigidTransform::from(Quat::from_axis_angle({0.2, 1.0, 0.3}, 0.45), {0.35, -0.1, 0.05});
  // The last pair parts them (the box turned apart from the sphere, as a hinged part): nothing kept may
  // serve.
  const std::vector<std::pair<RigidTransform, RigidTransform>> sphere_and_box{
      {RigidTransform{}, RigidTransform{}},
      {RigidTransform::translation({0.3, -0.1, 0.0}), RigidTransform::translation({0.3, -0.1, 0.0})},
      {turned, turned},
      {turned_on, turned_on},
      {turned_on, turned}};
  for (const auto& [sphere, box] : sphere_and_box) {
    const std::vector<RigidTransform> poses{RigidTransform{}, sphere, box};
    const Assembly& r = moving.assemble(poses);
    auto [g1, seam1] = grids();
    Assembler fresh(std::move(g1), seam1, {}, {});
    const Assembly& f = fresh.assemble(poses);
    for (std::size_t g = 0; g < 3; ++g)
      ASSERT_TRUE(r.iblank[g].storage() == f.iblank[g].storage()) << "grid " << g;
    ASSERT_EQ(r.receivers.size(), f.receivers.size());
    EXPECT_GT(r.stats.holes, 0);
    for (std::size_t n = 0; n < r.receivers.size(); ++n) {
      const Receiver &a = r.receivers[n], &b = f.receivers[n];
      ASSERT_EQ(a.orphan, b.orphan);
      ASSERT_EQ(a.donor.grid, b.donor.grid);
      ASSERT_EQ(a.donor.base, b.donor.base);
      for (int m = 0; m < 8; ++m)
        ASSERT_NEAR(a.donor.weights[std::size_t(m)], b.donor.weights[std::size_t(m)], 1e-12);
    }
  }
}

TEST(AssemblyBody, RefusesASuperblockWithTwoBodies) {
  std::vector<OversetGrid> g;
  g.push_back(box_grid({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, 0, -1, "a"));
  g.push_back(box_grid({1, 0, 0}, {2, 1, 1}, {2, 2, 2}, 0, 3, "b"));
  EXPECT_THROW(Assembler(std::move(g), {}, {}, {}), std::invalid_argument);
}

TEST(AssemblyBody, RefusesAnOpenBodyWithoutCappingNamingTheGrid) {
  // One wall face of a box: an open square sheet; without capping it cannot be closed.
  std::vector<OversetGrid> g;
  g.push_back(box_grid({-2, -2, -2}, {2, 2, 2}, {4, 4, 4}, 0, -1, "background"));
  OversetGrid plate = box_grid({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, 1, 0, "plate");
  plate.walls.push_back(whole(grid::Side::kmin, {2, 2, 2}));
  g.push_back(plate);
  AssemblyOptions o;
  o.cap_open_surfaces = false;
  try {
    Assembler bad(g, {}, {}, o);
    FAIL() << "an open surface was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plate"), std::string::npos) << e.what();
  }
  // Capped, the sheet closes (a flat body of zero volume) and the assembler builds.
  EXPECT_NO_THROW(Assembler(g, {}, {}, {}));
}

TEST(AssemblyBody, ClosingSurfaceClosesAnOpenBodyAsCappingDoes) {
  // A cube body [-0.5, 0.5]^3 whose imax face is not a wall: closed by a sheet from the deck (capping
  // off), or by capping alone. Background cells with centres inside (+-0.125, +-0.375) are holes.
  // The cube's walls are faces of five slab grids around it (the flow on their side, so the walls face
  // out of the cube), welded at the cube's edges; its +x face is open.
  const auto grids = [] {
    std::vector<OversetGrid> g;
    g.push_back(box_grid({-2, -2, -2}, {2, 2, 2}, {16, 16, 16}, 0, -1, "background"));
    const auto slab = [&](Vec3 lo, Vec3 hi, std::array<int, 3> n, grid::Side wall, const char* name) {
      OversetGrid s = box_grid(lo, hi, n, 1, 0, name);
      s.walls.push_back(whole(wall, n));
      g.push_back(s);
    };
    slab({-1.0, -0.5, -0.5}, {-0.5, 0.5, 0.5}, {2, 4, 4}, grid::Side::imax, "cube -x");
    slab({-0.5, -1.0, -0.5}, {0.5, -0.5, 0.5}, {4, 2, 4}, grid::Side::jmax, "cube -y");
    slab({-0.5, 0.5, -0.5}, {0.5, 1.0, 0.5}, {4, 2, 4}, grid::Side::jmin, "cube +y");
    slab({-0.5, -0.5, -1.0}, {0.5, 0.5, -0.5}, {4, 4, 2}, grid::Side::kmax, "cube -z");
    slab({-0.5, -0.5, 0.5}, {0.5, 0.5, 1.0}, {4, 4, 2}, grid::Side::kmin, "cube +z");
    return g;
  };
  std::vector<Vec3> sheet;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) sheet.push_back({0.5, -0.5 + 0.25 * i, -0.5 + 0.25 * j});
  AssemblyOptions no_cap;
  no_cap.cap_open_surfaces = false;
  EXPECT_THROW(Assembler(grids(), {}, {}, no_cap), std::invalid_argument);
  const std::vector<RigidTransform> poses(6);
  for (int variant = 0; variant < 2; ++variant) {
    std::vector<ClosingSurface> closing;
    if (variant == 0) closing.push_back({1, sheet_surface(sheet, 5, 5)});
    Assembler a(grids(), {}, closing, variant == 0 ? no_cap : AssemblyOptions{});
    const Assembly& r = a.assemble(poses);
    int holes_inside = 0;
    for_each_index(IndexBox{{0, 0, 0}, {16, 16, 16}}, [&](int i, int j, int k) {
      const Vec3 c = centre(a, 0, i, j, k);
      const bool inside = std::abs(c.x) < 0.5 && std::abs(c.y) < 0.5 && std::abs(c.z) < 0.5;
      if (inside) {
        ASSERT_EQ(r.iblank[0](i, j, k), grid::iblank_hole) << variant;
        ++holes_inside;
      }
      if (std::abs(c.x) > 1.5 || std::abs(c.y) > 1.5 || std::abs(c.z) > 1.5) {
        ASSERT_EQ(r.iblank[0](i, j, k), grid::iblank_active) << variant;
      }
    });
    EXPECT_EQ(holes_inside, 64);
    // Two fringe layers on each of the hole's 6 faces (4 x 4 cells); those of the five walled faces lie
    // in a slab and take donors there, the open face's 2 x 16 have no grid beside them: orphans.
    EXPECT_EQ(r.stats.receivers, 6 * 2 * 16) << variant;
    EXPECT_EQ(r.stats.orphans, 2 * 16) << variant;
  }
}
