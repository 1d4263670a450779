#include <gtest/gtest.h>

#include "grid/derived_block.hpp"
#include "grid/generators.hpp"
#include "grid/interface_detection.hpp"
#include "grid/patch_match.hpp"
#include "mapped_block.hpp"

using namespace freeflight;
using namespace freeflight::grid;

namespace {
// A (8 x 4 x 2 cells, x 0..2) and B (4 x 4 x 2, x 2..3) sharing the plane x = 2, B shifted up by half its
// height: A's imax face j 2..4 meets B's imin face j 0..2. Curved in y-z so no two patches look alike.
std::vector<StructuredBlock> shifted_pair() {
  auto f = [](double x0, double y0) {
    return [=](int i, int j, int k) {
      const double y = y0 + 0.25 * j, z = 0.5 * k;
      return Vec3{x0 + 0.25 * i + 0.01 * y * y, y, z + 0.02 * y};
    };
  };
  return {grid::testing::mapped_block({8, 4, 2}, f(0.0, 0.0), "A"),
          grid::testing::mapped_block({4, 4, 2}, f(2.0, 0.5), "B")};
}
}  // namespace

TEST(PatchMatch, FindsTheTransformOfTwoDeckPatches) {
  auto blocks = shifted_pair();
  const auto f = match_patches(blocks, 0, Side::imax, {{0, 2, 0}, {8, 4, 2}}, 1, Side::imin,
                               {{0, 0, 0}, {4, 2, 2}}, {0, 0, 0}, 1e-6);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->cells, (IndexBox{{7, 2, 0}, {8, 4, 2}}));  // the boundary layer
  EXPECT_EQ(f->to_donor, (IndexTransform{{0, 1, 2}, {1, 1, 1}, {-8, -2, 0}}));
  const auto found = find_interfaces(blocks, nullptr, 1e-6);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].to_donor, f->to_donor);
  EXPECT_TRUE(patch_vertices_match(blocks, found[1], 1e-6));
  // Patches that do not meet (B's upper half), or of different sizes, give nothing.
  EXPECT_FALSE(match_patches(blocks, 0, Side::imax, {{0, 2, 0}, {8, 4, 2}}, 1, Side::imin,
                             {{0, 2, 0}, {4, 4, 2}}, {0, 0, 0}, 1e-6));
  EXPECT_FALSE(match_patches(blocks, 0, Side::imax, {{0, 1, 0}, {8, 4, 2}}, 1, Side::imin,
                             {{0, 0, 0}, {4, 2, 2}}, {0, 0, 0}, 1e-6));
  // A CGNS transform given with the patch: right and wrong.
  BlockInterface given = *f;
  given.to_donor = from_cgns({1, 2, 3}, {8, 2, 0}, {0, 0, 0});
  EXPECT_TRUE(patch_vertices_match(blocks, given, 1e-6));
  given.to_donor = from_cgns({1, -2, -3}, {8, 2, 0}, {0, 2, 2});  // turned half a turn about i
  EXPECT_FALSE(patch_vertices_match(blocks, given, 1e-6));
}

TEST(PatchMatch, EveryOrientationOfTheDonor) {
  const auto base = shifted_pair();
  for (const IndexTransform& t : proper_orientations()) {
    std::vector<StructuredBlock> blocks = base;
    blocks[1] = reoriented(base[1], t);
    const IndexTransform m = anchored(t, base[1].cells());
    // B's old imin face, j 0..2, in its new indices.
    const IndexBox old{{0, 0, 0}, {1, 2, 2}};
    const auto a = m.cell(old.lo);
    const auto b = m.cell({0, 1, 1});
    IndexBox now;
    for (int e = 0; e < 3; ++e) {
      now.lo[e] = std::min(a[e], b[e]);
      now.hi[e] = std::max(a[e], b[e]) + 1;
    }
    const Side side = side_of(t.axis[0], t.sign[0] < 0);
    const auto f =
        match_patches(blocks, 0, Side::imax, {{7, 2, 0}, {8, 4, 2}}, 1, side, now, {0, 0, 0}, 1e-6);
    ASSERT_TRUE(f) << t.cgns_code(0) << t.cgns_code(1) << t.cgns_code(2);
    EXPECT_EQ(f->to_donor, compose(IndexTransform{{0, 1, 2}, {1, 1, 1}, {-8, -2, 0}}, m));
  }
}

TEST(PatchMatch, PeriodicPairWithATranslation) {
  BoxParams p;
  p.cells = {3, 2, 4};
  p.hi = {1, 1, 2};
  const std::vector<StructuredBlock> blocks{make_box(p)};
  const IndexBox bottom{{0, 0, 0}, {3, 2, 1}}, top{{0, 0, 3}, {3, 2, 4}};
  EXPECT_FALSE(match_patches(blocks, 0, Side::kmin, bottom, 0, Side::kmax, top, {0, 0, 0}, 1e-6));
  const auto f = match_patches(blocks, 0, Side::kmin, bottom, 0, Side::kmax, top, {0, 0, -2}, 1e-6);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->to_donor, (IndexTransform{{0, 1, 2}, {1, 1, 1}, {0, 0, 4}}));
  EXPECT_TRUE(patch_vertices_match(blocks, reversed(*f), 1e-6));
}
