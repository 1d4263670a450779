// The wall surface as VTK PolyData (coupling/flow_surface_output.hpp): one quad per wall face with the
// face state's fields. tests/coupling/check_surface_vtp.py runs the test below and reads the file with
// VTK's own reader (the geometry, the normals' orientation, every field's values).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "coupling/flow_surface_output.hpp"
#include "flow/gas.hpp"
#include "grid/generators.hpp"
#include "test_files.hpp"

namespace freeflight::coupling {
namespace {

namespace fs = std::filesystem;
constexpr double gam = 1.4;

// Two boxes side by side: box 0's jmin wall in body 0; box 1's jmin wall in body 1, its jmax wall in
// body 0, its kmin wall in none; p = 0.8 + 0.1 x, flow along x at 0.5.
FlowBlockSet two_boxes() {
  FlowBlockSet set;
  std::vector<std::int64_t> cells;
  for (int b = 0; b < 2; ++b) {
    grid::BoxParams bp;
    bp.lo = {double(b), 0.0, 0.0};
    bp.hi = {double(b) + 1.0, 1.0, 0.5};
    bp.cells = {3, 2, 2};
    bp.index = b;
    flow::FlowBlock fb;
    fb.grid = grid::make_box(bp);
    const IndexBox all{{0, 0, 0}, bp.cells};
    fb.boundaries = {{flow::BcKind::tangent_wall, flow::Side::jmin, all, b},
                     {flow::BcKind::farfield, flow::Side::imin, all, 0}};
    if (b == 1) {
      fb.boundaries.push_back({flow::BcKind::tangent_wall, flow::Side::jmax, all, 0});
      fb.boundaries.push_back({flow::BcKind::tangent_wall, flow::Side::kmin, all, -1});
    }
    flow::initialise_block(fb, flow::freestream_primitive(0.5, 0.0, 0.0, gam), gam);
    for_each_index(fb.w.layout().with_ghosts(), [&](int i, int j, int k) {
      fb.w(i, j, k, flow::p_p) = 0.8 + 0.1 * fb.metrics.centroid(i, j, k).x;
    });
    set.local.push_back(std::move(fb));
    cells.push_back(12);
  }
  set.distribution = parallel::distribute_blocks(cells, 1, 0);
  set.names = {"box0", "box1"};
  return set;
}

TEST(FlowSurfaceOutput, WritesEveryWallFace) {
  const char* env = std::getenv("FF_SURFACE_VTP_DIR");  // set by check_surface_vtp.py
  const fs::path dir = env ? fs::path(env) : test::scratch_dir("ff_test_surface_", "vtp");
  std::vector<fs::path> recorded;
  const fs::path f = write_flow_surface(dir, "flow", 3, two_boxes(), gam, 1.0 / gam, 0.125, 0.75,
                                        [&](const fs::path& p) { recorded.push_back(p); });
  EXPECT_EQ(f, dir / "flow_surface_000003.vtp");
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_EQ(recorded[0], f);
  EXPECT_GT(fs::file_size(f), 24u * 4u * 3u * 8u);  // 24 quads of 4 corners
}

TEST(FlowSurfaceOutput, WritesNothingWithoutAWall) {
  FlowBlockSet set = two_boxes();
  for (flow::FlowBlock& fb : set.local)
    for (flow::BoundaryRegion& r : fb.boundaries) r.kind = flow::BcKind::symmetry;
  const fs::path dir = test::scratch_dir("ff_test_surface_", "none");
  bool recorded = false;
  EXPECT_TRUE(write_flow_surface(dir, "flow", 0, set, gam, 1.0 / gam, 0.125, 0.0, [&](const fs::path&) {
                recorded = true;
              }).empty());
  EXPECT_FALSE(recorded);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace freeflight::coupling
