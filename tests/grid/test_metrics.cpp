#include <gtest/gtest.h>
#include <algorithm>

#include <cmath>
#include <functional>
#include <random>

#include "core/error.hpp"
#include "core/quat.hpp"
#include "grid/metrics.hpp"
#include "mapped_block.hpp"

using namespace freeflight;
using namespace freeflight::grid;
using freeflight::grid::testing::mapped_block;

namespace {

constexpr double eps = 2.220446049250313e-16;

// A smooth, stretched, non-orthogonal, non-affine map of the index space (cells are general trilinear
// hexes with non-planar faces).
Vec3 wavy(int i, int j, int k) {
  const double a = 0.1 * i, b = 0.13 * j, c = 0.07 * k;
  return {a + 0.3 * b + 0.02 * std::sin(5 * b + 3 * c) + 0.01 * a * a,
          b + 0.1 * c + 0.03 * std::sin(4 * a) * std::cos(2 * c),
          c + 0.2 * a + 0.015 * std::sin(3 * a + 6 * b)};
}

// Exact volume of the trilinear hex through the 8 vertices of cell (i, j, k): det J of the trilinear
// map is at most quadratic in each of (xi, eta, zeta), so 2-point Gauss per direction is exact.
double trilinear_volume(const StructuredBlock& b, int i, int j, int k) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0.0;
  for (double z : g)
    for (double y : g)
      for (double x : g) {
        Vec3 dxi{}, deta{}, dzeta{};
        for (int c = 0; c < 2; ++c)
          for (int bb = 0; bb < 2; ++bb)
            for (int a = 0; a < 2; ++a) {
              const Vec3 p = b.vertex(i + a, j + bb, k + c);
              const double wx = a ? x : 1 - x, wy = bb ? y : 1 - y, wz = c ? z : 1 - z;
              dxi += p * ((a ? 1.0 : -1.0) * wy * wz);
              deta += p * (wx * (bb ? 1.0 : -1.0) * wz);
              dzeta += p * (wx * wy * (c ? 1.0 : -1.0));
            }
        v += 0.125 * dot(dxi, cross(deta, dzeta));
      }
  return v;
}

// Outward area vectors of the six faces of cell (i, j, k), summed.
Vec3 closure(const BlockMetrics& m, int i, int j, int k) {
  Vec3 s{};
  for (int d = 0; d < 3; ++d) {
    const int di = d == 0, dj = d == 1, dk = d == 2;
    s += m.area(d, i + di, j + dj, k + dk) - m.area(d, i, j, k);
  }
  return s;
}

}  // namespace

TEST(Metrics, BoxHasExactAreasVolumesCentroids) {
  const double dx = 0.5, dy = 0.25, dz = 2.0;
  const auto b = mapped_block({4, 3, 2}, [&](int i, int j, int k) {
    return Vec3{1 + dx * i, -2 + dy * j, dz * k};
  });
  const BlockMetrics m = checked_metrics(b);
  // Every product below is of dyadic numbers, so results are exact up to one rounding (4 eps margin).
  for_each_index(b.cell_box().grown(block_ghosts), [&](int i, int j, int k) {
    EXPECT_NEAR(m.volume(i, j, k), dx * dy * dz, 4 * eps);
    const Vec3 c = m.centroid(i, j, k);
    EXPECT_NEAR(c.x, 1 + dx * (i + 0.5), 4 * eps * 4);
    EXPECT_NEAR(c.y, -2 + dy * (j + 0.5), 4 * eps * 4);
    EXPECT_NEAR(c.z, dz * (k + 0.5), 4 * eps * 8);
  });
  EXPECT_EQ(m.area(0, 4, 0, 0).x, dy * dz);  // toward +i
  EXPECT_EQ(m.area(1, 0, 3, 1).y, dx * dz);
  EXPECT_EQ(m.area(2, 3, 2, 2).z, dx * dy);
  EXPECT_EQ(m.area(0, 4, 0, 0).y, 0.0);
  const Vec3 fc = face_centroid(b.vertices(), 0, 4, 1, 1);
  EXPECT_DOUBLE_EQ(fc.x, 3.0);
  EXPECT_DOUBLE_EQ(fc.y, -2 + 1.5 * dy);
  EXPECT_DOUBLE_EQ(fc.z, 1.5 * dz);
}

TEST(Metrics, SkewedParallelepipedMatchesDeterminant) {
  // Affine map x = A i: every cell is the parallelepiped of A's columns, V = det A, S_i = A_j x A_k.
  const Vec3 a0{1.0, 0.3, -0.2}, a1{0.4, 0.9, 0.1}, a2{-0.3, 0.25, 1.2};
  const auto b = mapped_block({3, 3, 3}, [&](int i, int j, int k) { return a0 * i + a1 * j + a2 * k; });
  const BlockMetrics m = checked_metrics(b);
  const double det = dot(a0, cross(a1, a2));
  const Vec3 si = cross(a1, a2), sj = cross(a2, a0), sk = cross(a0, a1);
  // Coordinates up to ~7 in size; round-off of a triple product of such numbers ~1e-14.
  const double tol = 1e-14;
  for_each_index(b.cell_box(), [&](int i, int j, int k) {
    EXPECT_NEAR(m.volume(i, j, k), det, tol);
    const Vec3 c = m.centroid(i, j, k), ce = a0 * (i + 0.5) + a1 * (j + 0.5) + a2 * (k + 0.5);
    EXPECT_NEAR(norm(c - ce), 0.0, tol);
    EXPECT_NEAR(norm(m.area(0, i, j, k) - si), 0.0, tol);
    EXPECT_NEAR(norm(m.area(1, i, j, k) - sj), 0.0, tol);
    EXPECT_NEAR(norm(m.area(2, i, j, k) - sk), 0.0, tol);
  });
}

TEST(Metrics, GeneralHexVolumeIsTheTrilinearVolume) {
  // Random non-planar hexes: the (1/3) sum x_f . S_f volume is exactly the trilinear hex volume.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  StructuredBlock b("random", 0, {3, 2, 2}, "test:random");
  for_each_index(b.vertex_box(), [&](int i, int j, int k) {
    b.set_vertex(i, j, k, Vec3{i + u(rng), j + u(rng), k + u(rng)});
  });
  extrapolate_ghost_vertices(b);
  const BlockMetrics m = checked_metrics(b);
  for_each_index(b.cell_box(), [&](int i, int j, int k) {
    // Unit-sized cells; both are sums of a few dozen O(1) products: 1e-14 is round-off.
    EXPECT_NEAR(m.volume(i, j, k), trilinear_volume(b, i, j, k), 1e-14);
    EXPECT_GT(m.volume(i, j, k), 0.3);  // a real check that volumes are not trivially tiny
  });
}

TEST(Metrics, FacesOfEveryCellCloseIncludingGhosts) {
  const auto b = mapped_block({10, 8, 6}, wavy);
  const BlockMetrics m = checked_metrics(b);
  double worst = 0.0;
  for_each_index(b.cell_box().grown(block_ghosts), [&](int i, int j, int k) {
    const double scale = norm(m.area(0, i, j, k)) + norm(m.area(1, i, j, k)) + norm(m.area(2, i, j, k));
    worst = std::max(worst, norm(closure(m, i, j, k)) / scale);
  });
  // Each component of the sum is a handful of roundings of O(scale) numbers.
  EXPECT_LT(worst, 8 * eps);
}

TEST(Metrics, DivergenceTheoremForLinearFields) {
  // On affine cells, sum_f F(x_f) . S_f = (div F) V exactly for every linear F = A x + c.
  const Vec3 a0{1.0, 0.2, 0.0}, a1{0.3, 0.8, 0.1}, a2{0.0, -0.2, 0.9};
  const auto affine = mapped_block({4, 4, 4}, [&](int i, int j, int k) {
    return a0 * i + a1 * j + a2 * k + Vec3{5, 6, 7};
  });
  const Mat3 A{{{0.7, -1.3, 2.0}, {0.4, 1.1, -0.5}, {3.0, 0.2, -2.5}}};
  const Vec3 c{1.0, -2.0, 0.5};
  const double divF = 0.7 + 1.1 - 2.5;
  auto flux_sum = [&](const StructuredBlock& g, const BlockMetrics& m, auto field, int i, int j, int k) {
    double s = 0.0;
    for (int d = 0; d < 3; ++d) {
      const int di = d == 0, dj = d == 1, dk = d == 2;
      s += dot(field(face_centroid(g.vertices(), d, i + di, j + dj, k + dk)),
               m.area(d, i + di, j + dj, k + dk));
      s -= dot(field(face_centroid(g.vertices(), d, i, j, k)), m.area(d, i, j, k));
    }
    return s;
  };
  const BlockMetrics ma = checked_metrics(affine);
  for_each_index(affine.cell_box(), [&](int i, int j, int k) {
    // Fields up to ~30 on O(1) faces: 1e-13 is round-off of the 6-term sum.
    EXPECT_NEAR(flux_sum(
                    affine, ma, [&](Vec3 x) { return A * x + c; }, i, j, k),
                divF * ma.volume(i, j, k), 1e-13);
  });
  // On general (non-affine) cells the identity holds exactly for F = x (div 3) and any constant F.
  const auto b = mapped_block({6, 5, 4}, wavy);
  const BlockMetrics m = checked_metrics(b);
  for_each_index(b.cell_box(), [&](int i, int j, int k) {
    const double v = m.volume(i, j, k);
    EXPECT_NEAR(flux_sum(
                    b, m, [](Vec3 x) { return x; }, i, j, k),
                3 * v, 64 * eps);
    EXPECT_NEAR(flux_sum(
                    b, m,
                    [](Vec3) {
                      return Vec3{1.0, -2.0, 3.0};
                    },
                    i, j, k),
                0.0, 64 * eps);
  });
}

TEST(Metrics, RigidMotionOfVerticesOrMetricsAgree) {
  auto b = mapped_block({5, 4, 3}, wavy);
  BlockMetrics m = checked_metrics(b);
  BlockMetrics moved = m;
  const GhostedArray<double> original_volume = m.volume;
  const RigidTransform t =
      RigidTransform::rotation_about(to_matrix(Quat::from_axis_angle({1, 2, 3}, 0.7)), {0.5, 0.2, -1});
  apply_transform(b, t);
  update_metrics(b, m);
  transform_metrics(moved, t);
  for_each_index(b.cell_box().grown(block_ghosts), [&](int i, int j, int k) {
    EXPECT_EQ(moved.volume(i, j, k), original_volume(i, j, k));  // transform_metrics keeps V bit for bit
    // Volumes of O(1e-3) cells recomputed from rotated coordinates: relative round-off ~1e-13.
    EXPECT_NEAR(m.volume(i, j, k), moved.volume(i, j, k), 1e-13 * std::abs(moved.volume(i, j, k)) + 1e-18);
    EXPECT_NEAR(norm(m.centroid(i, j, k) - moved.centroid(i, j, k)), 0.0, 1e-14);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(norm(m.area(d, i, j, k) - moved.area(d, i, j, k)), 0.0, 1e-15);
  });
}

// place_metrics moves a reference into another block's metrics: the same as transform_metrics on a copy,
// bit for bit, with the volumes the reference's; a reference of another size is refused.
TEST(Metrics, PlaceMetricsIsTheReferenceMovedInPlace) {
  const auto b = mapped_block({5, 4, 3}, wavy);
  const BlockMetrics reference = checked_metrics(b);
  BlockMetrics placed = reference, moved = reference;
  const RigidTransform t =
      RigidTransform::rotation_about(to_matrix(Quat::from_axis_angle({-1, 2, 0.5}, 1.1)), {0.3, -0.2, 0.7});
  for (int again = 0; again < 2; ++again)
    place_metrics(t, reference, placed);  // from the reference each time
  transform_metrics(moved, t);
  auto same = [](const GhostedArray<double>& a, const GhostedArray<double>& c) {
    return a.storage().size() == c.storage().size() &&
           std::equal(a.storage().begin(), a.storage().end(), c.storage().begin());
  };
  EXPECT_TRUE(same(placed.volume, reference.volume));
  EXPECT_TRUE(same(placed.cell_centroid, moved.cell_centroid));
  for (int d = 0; d < 3; ++d) {
    EXPECT_TRUE(same(placed.face_area[d], moved.face_area[d])) << d;
  }
  BlockMetrics other = checked_metrics(mapped_block({5, 4, 4}, wavy));
  EXPECT_THROW(place_metrics(t, reference, other), std::invalid_argument);
}

TEST(Metrics, ExtrapolatedGhostsAreExactForAffineGrids) {
  const Vec3 a0{1.0, 0.3, -0.2}, a1{0.4, 0.9, 0.1}, a2{-0.3, 0.25, 1.2};
  const auto b = mapped_block({2, 3, 2}, [&](int i, int j, int k) { return a0 * i + a1 * j + a2 * k; });
  for_each_index(b.vertices().layout().with_ghosts(), [&](int i, int j, int k) {
    // x[-2] = 3 x[0] - 2 x[1] (and repeated per direction) amplifies the rounding of coordinates of
    // size ~5 by a few: 1e-14 relative to that size.
    EXPECT_NEAR(norm(b.vertex(i, j, k) - (a0 * i + a1 * j + a2 * k)), 0.0, 5e-14);
  });
}

namespace {
std::string message_of(const std::function<void()>& check) {
  try {
    check();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}
// The refusal of the metrics' check, which the check from the block alone must repeat word for word.
std::string refusal(const StructuredBlock& b) {
  const std::string from_metrics = message_of([&] { checked_metrics(b); });
  EXPECT_EQ(message_of([&] { validate_geometry(b); }), from_metrics);
  return from_metrics;
}
}  // namespace

TEST(Metrics, DegenerateCellIsRefusedWithItsIndex) {
  // Vertex plane i = 3 pulled onto i = 2 for j >= 2 collapses cells (i=2, j>=2) (0-based) to zero volume.
  const auto b = mapped_block(
      {5, 4, 3},
      [](int i, int j, int k) {
        return Vec3{double(i == 3 && j >= 2 ? 2 : i), double(j), double(k)};
      },
      "collapsed");
  const std::string msg = refusal(b);
  EXPECT_NE(msg.find("degenerate"), std::string::npos) << msg;
  // Cells (2, 1, *) are only half collapsed; the first zero-volume cell is (2, 2, 0), 1-based (3, 3, 1).
  EXPECT_NE(msg.find("(3, 3, 1)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test:collapsed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("block 1 'collapsed'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1-based"), std::string::npos) << msg;
}

TEST(Metrics, InvertedCellIsRefusedWithItsIndex) {
  // The last vertex plane i = 5 pushed back past i = 4 (to 3.5): the last layer of cells (4, *, *) is
  // turned inside out (volume -0.5), the rest of the block is untouched and right-handed.
  const auto b = mapped_block(
      {5, 4, 4},
      [](int i, int j, int k) {
        return Vec3{i == 5 ? 3.5 : double(i), double(j), double(k)};
      },
      "inverted");
  const std::string msg = refusal(b);
  EXPECT_NE(msg.find("inverted cell"), std::string::npos) << msg;
  EXPECT_NE(msg.find("negative volume -0.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(5, 1, 1)"), std::string::npos) << msg;
}

TEST(Metrics, FoldedCellIsRefusedThoughItsVolumeIsPositive) {
  // One vertex moved through the opposite face's corner region: positive total volume, folded corner.
  const auto b = mapped_block(
      {3, 3, 3},
      [](int i, int j, int k) {
        if (i == 2 && j == 2 && k == 2)
          return Vec3{0.8, 0.8, 0.8};  // lower corner of cell (2,2,2) pulled inside cell (1,1,1)
        return Vec3{double(i), double(j), double(k)};
      },
      "folded");
  const std::string msg = refusal(b);
  EXPECT_NE(msg.find("inverted (folded)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(2, 2, 2)"), std::string::npos) << msg;
}

TEST(Metrics, LeftHandedBlockIsRefused) {
  const auto b = mapped_block(
      {4, 3, 2},
      [](int i, int j, int k) {
        return Vec3{double(i), double(j), -double(k)};
      },
      "mirror");
  const std::string msg = refusal(b);
  EXPECT_NE(msg.find("left-handed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("24 of 24"), std::string::npos) << msg;
}

TEST(Metrics, GoodWavyGridIsAccepted) { EXPECT_EQ(refusal(mapped_block({10, 8, 6}, wavy)), "accepted"); }
