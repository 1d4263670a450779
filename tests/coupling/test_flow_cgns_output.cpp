// The flow run's CGNS file: every block a zone in block order with its vertices, the VTK output's
// variables under their CGNS names, the cell iblank, and the time; accepted by cgnscheck.
#include <cgnslib.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "../grid/test_cgns_check.hpp"
#include "coupling/flow_cgns_output.hpp"
#include "coupling/flow_output.hpp"
#include "flow/flow_block.hpp"
#include "grid/generators.hpp"
#include "test_files.hpp"

namespace freeflight::coupling {
namespace {

namespace fs = std::filesystem;

FlowBlockSet two_blocks() {
  FlowBlockSet set;
  for (int b = 0; b < 2; ++b) {
    grid::BoxParams p;
    p.lo = {double(b), 0.0, 0.0};
    p.hi = {double(b) + 1.0, 1.0, 0.5};
    p.cells = {3 + b, 2, 2};
    flow::FlowBlock fb;
    fb.grid = grid::make_box(p);
    fb.grid.set_name("left");  // the same name twice: the second zone is renamed
    flow::initialise_block(fb, {1.0 + b, 0.5, 0.1, 0.0, 1.0 / 1.4}, 1.4);
    fb.grid.iblank()(1, 0, 0) = grid::iblank_fringe;
    set.names.push_back(fb.grid.name());
    set.labels.push_back(fb.grid.name());
    set.cells.push_back(fb.cells());
    set.local.push_back(std::move(fb));
  }
  set.distribution.owner = {0, 0};
  set.distribution.local = {0, 1};
  return set;
}

TEST(FlowCgnsOutput, EveryBlockIsAZoneWithTheVtkVariables) {
  const fs::path dir = test::scratch_dir("ff_test_flow_cgns_output_", "zones");
  const FlowBlockSet set = two_blocks();
  std::vector<fs::path> recorded;
  const fs::path file = write_flow_cgns(dir, "flow", 7, set, 1.4, legacy_frame_velocities(set), 0.25,
                                        [&](const fs::path& p) { recorded.push_back(p); });
  EXPECT_EQ(file, dir / "flow_000007.cgns");
  EXPECT_EQ(recorded, std::vector<fs::path>{file});
  ASSERT_TRUE(fs::exists(file));

  int fn = 0;
  ASSERT_EQ(cg_open(file.c_str(), CG_MODE_READ, &fn), CG_OK) << cg_get_error();
  int nzones = 0;
  ASSERT_EQ(cg_nzones(fn, 1, &nzones), CG_OK);
  ASSERT_EQ(nzones, 2);
  // The library lists zones by name ("block2" before "left"), whatever the order they were written in.
  for (int z = 1; z <= 2; ++z) {
    char name[33] = {};
    cgsize_t size[9] = {};
    ASSERT_EQ(cg_zone_read(fn, 1, z, name, size), CG_OK);
    EXPECT_STREQ(name, z == 1 ? "block2" : "left");
    const flow::FlowBlock& fb = set.local[z == 1 ? 1 : 0];
    int nfields = 0;
    ASSERT_EQ(cg_nfields(fn, 1, z, 1, &nfields), CG_OK);
    EXPECT_EQ(nfields, flow::out_count + 1);
    const auto n = fb.cells();
    cgsize_t cmin[3] = {1, 1, 1}, cmax[3] = {n[0], n[1], n[2]};
    const std::size_t nc = std::size_t(fb.grid.cell_count());
    const GhostedArray<double> f = flow::output_fields(fb, 1.4, fb.motion.velocity);
    for (int c = 0; c < flow::out_count; ++c) {
      std::vector<double> v(nc);
      const std::string& field = cgns_output_names()[std::size_t(c)];
      ASSERT_EQ(cg_field_read(fn, 1, z, 1, field.c_str(), CGNS_ENUMV(RealDouble), cmin, cmax, v.data()),
                CG_OK)
          << field;
      EXPECT_EQ(v[1], f(1, 0, 0, c)) << field;  // cell (1, 0, 0) is the second value: i fastest
    }
    std::vector<int> ib(nc);
    ASSERT_EQ(cg_field_read(fn, 1, z, 1, "Iblank", CGNS_ENUMV(Integer), cmin, cmax, ib.data()), CG_OK);
    EXPECT_EQ(ib[0], grid::iblank_active);
    EXPECT_EQ(ib[1], grid::iblank_fringe);
    cgsize_t vmin[3] = {1, 1, 1}, vmax[3] = {n[0] + 1, n[1] + 1, n[2] + 1};
    std::vector<double> x(std::size_t(fb.grid.vertex_box().count()));
    ASSERT_EQ(cg_coord_read(fn, 1, z, "CoordinateX", CGNS_ENUMV(RealDouble), vmin, vmax, x.data()), CG_OK);
    EXPECT_EQ(x[1], fb.grid.vertex(1, 0, 0).x);
  }
  cg_close(fn);

  if (!test::have_cgnscheck())
    GTEST_SKIP() << "cgnscheck not found (Debian cgns-convert; scripts/install-deps)";
  const auto report = test::cgnscheck_report(file);
  ASSERT_TRUE(report);
  int user_names = 0;
  EXPECT_EQ(test::cgnscheck_findings(*report, &user_names), std::vector<std::string>{}) << *report;
  EXPECT_EQ(user_names, 2 * 6);  // per zone Iblank, VelocityRelativeX/Y/Z, MachRelative, Energy...Relative
}

}  // namespace
}  // namespace freeflight::coupling
